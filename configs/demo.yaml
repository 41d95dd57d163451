# The demo (./run): a short, coarse healthy ureter segment, coupled (issue 6): the first 3 cm of
# the default ureter (geometry/centerline_default.csv), its nonlinear wall (Mesh 5's section,
# 3,600 tets, both end rings clamped, held in place by the intra-abdominal pressure), urine
# inside and around it on 16 x 18 x 150 cells, the solid and the fluid as two programs of one
# MPMD job. Table 6.1's healthy case (simulation 2) over this segment: contraction A (1200 dyn,
# 3.5 cm/s, from 0.4 cm: B, distal, starts beyond it), 0.4 mmHg between the lumen's openings
# scaled to the segment (3 cm of 22.5: 71 Ba), urine at 0.01 cm/s, explicit coupling under the
# Robin condition (coupling.robin: the wall gives way to the fluid's force as its own mass would;
# Robin number about 400 at these steps). 50 ms at 0.25 ms steps: the contraction's first 1.75
# mm, under a minute on 2 cores.
# It leaves, in out/demo: coupled.xdmf (ParaView: the fluid's grid, the wall and the IB points
# together), lumen.csv and lumen_sections.csv (the lumen's flow, bolus velocity, pressure
# gradient and reflux behind A), wall_shear_stress.csv, rings.csv, and their plots
# (tools/plot_coupled.py: lumen_vs_time.png, wall_shear_stress.png, lumen_sections.png).
# Why these settings (README "The coupled ureter", "The Robin condition"): the intra-abdominal
# pressure is on because without it the clamped soft segment buckles sideways under the
# contraction (the solid alone: a section's centre drifts 0.52 cm by 0.1 s; with it, 0.003 cm);
# explicit Robin, because the plain explicit scheme is unstable here (the added mass), the
# implicit one (`--set "coupling={scheme: implicit, relaxation: 0.1, acceleration: aitken}"`)
# takes 12 fluid steps a window and at 0.125 ms steps blows up, while the Robin run's figures
# converge as the step is halved (its slip falling with it); 50 ms stops short of the segment's
# snap at 57 ms (README "The segment"); the fluid's box holds the lumen and two cells around it.
scene: demo
time: {end: 50 ms, fluid_dt: 0.25 ms, solid_dt: 4e-6 s}
output: {dir: out/demo, series_every: 0.5 ms, fields_every: 5 ms}
fluid:
  ranks: 1
  density: 1 g/cm3
  viscosity: 0.01 P
  viscous: crank_nicolson
  initial: {velocity: [0, 0, 0.01 cm/s]}
  grid: {cells: [16, 18, 150], lower: [-0.16 cm, -0.16 cm, 0], upper: [0.16 cm, 0.2 cm, 3.01 cm]}
  boundaries:
    z_lo: [{region: lumen, pressure: 71 Ba}, {pressure: 0 Ba}]
    z_hi: [{region: lumen, pressure: 0 Ba}, {pressure: 0 Ba}]
    others: {pressure: 0 Ba}
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-8}
  immersed_boundary: {kernel: peskin_4, tolerance: 1e-4, max_iterations: 100}
solid:
  threads: 1
  ib_points: {h: 0.035 cm}
  mesh:
    generate: ureter
    resolution: mesh5
    layers: 3
    segment: [0 cm, 3 cm]
    element_size: 0.2 cm
    centerline: geometry/centerline_default.csv
    cross_section: {shape: star, points: 5, lumen_area: 2 mm2, depth: 0.1, outer_radius: 0.25 cm,
                    sampling: lumen_arc_length}
  material: {model: equivalent_strain_table, table: materials/ureter_fung.csv, poisson: 0.35,
             density: 1 g/cm3, damping: 5 P, bulk_strain: volumetric}
  effects:
    - fixed_nodes: {sets: [end_proximal, end_distal], components: xyz}
    - intra_abdominal_pressure: {law: constant, pressure: 4000 Ba}
    - contraction: {name: A, model: time_window, force_per_node: 1200 dyn, window: 0.3 s,
                    speed: 3.5 cm/s, start: 0.4 cm}
    - contact: {modulus: 100 kPa, damping: 0.2}
coupling: {scheme: explicit, substeps: auto, robin: 1}
diagnostics: [lumen_flow]
