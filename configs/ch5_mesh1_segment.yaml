# Issue 3, acceptance 4's fine-mesh hard case: a 2 cm segment of the default ureter at Mesh 1
# (Table 4.1's finest section, 70 around x 6 layers = 420 nodes) under the time-window contraction
# of ch5_time_window_quick.yaml for 0.1 s, at the same wall and damping. What it shows is that the
# finest mesh runs stably and what its stable step is (summary time_step: the 5 P damping's
# viscous limit rho h^2 / (4 mu) on its thinnest element sets it).
scene: ch5_mesh1_segment
time: {end: 0.1 s, solid_dt: auto}
output:
  dir: out/ch5_mesh1_segment
  series_every: 1 ms
  fields_every: 0.05 s
  probes: [{name: mid, arc_length: 11.3 cm}]
solid:
  threads: 2
  mesh:
    generate: ureter
    resolution: mesh1
    segment: [10.3 cm, 12.3 cm]
    element_size: 0.7 cm
    centerline: geometry/centerline_default.csv
    cross_section: {shape: star, points: 5, lumen_area: 2 mm2, depth: 0.4, outer_radius: 0.25 cm,
                    sampling: lumen_arc_length}
  material: {model: equivalent_strain_table, table: materials/ureter_fung.csv, poisson: 0.35,
             density: 1 g/cm3, damping: 5 P, bulk_strain: volumetric}
  effects:
    - fixed_nodes: {sets: [end_proximal, end_distal], components: xyz}
    - intra_abdominal_pressure: {law: constant, pressure: 4000 Ba}
    - contraction: {name: A, model: time_window, pressure: 9.6 kPa, window: 2.3 s,
                    speed: 3.5 cm/s, start: 10.3 cm, ramp: 0.02 s}
    - contact: {modulus: 100 kPa, damping: 0.2}
