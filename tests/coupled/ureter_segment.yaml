# The coupled ureter segment without the intra-abdominal pressure (issue 6; README "The segment:
# buckling, the intra-abdominal pressure and a snap"):
# the first 3 cm of the default ureter (straight for 1.5 cm, then curving 0.04 cm by 3 cm), the
# nonlinear wall, contraction A (Table 6.1's 1200 dyn, time window, 3.5 cm/s from 0.4 cm) and
# 71 Ba between the lumen's openings (0.4 mmHg over the whole ureter, scaled to this segment's
# 3 cm of 22.5), urine at 0.01 cm/s, implicit coupling. Not a scene of Table 6.1: the first
# 10 ms of one, run by ctest coupled_ureter_segment (label long). It starts (region: lumen
# opens on the solid's end rings, the fluid checks it holds every point) and, with Aitken's
# relaxation from 0.1, runs its 20 windows: 26 iterations a window on average, 3 at the cap of
# 50 (the worst off by 0.06 of the wall's motion), the urine's top speed 30 cm/s at 7 ms,
# 1.9 min on 2 cores. IQN-ILS, the default elsewhere, diverges here in the first window. Why:
# - under the contraction the forcing's CG (chunks of 8, stopped when a chunk does not cut the
#   residual by a third) can stop after its first chunk with the points' slip at 100% of the
#   flow's speed, so the fluid's answer to the solid's estimate is not smooth in it: IQN-ILS's
#   least squares over past pairs fits that noise (it repeated one estimate 45 times to the
#   cap), Aitken's one factor does not;
# - the forcing at the open inlet face cannot hold the wall's first rows of points: slip
#   0.44 cm/s there against the wall's 0.003 cm/s at 1 ms (the same leak as the coupled tube's
#   faces, README test 1);
# - the added mass, hundreds of times the wall's: relaxation 0.5 with IQN-ILS grew capped
#   windows 0.05, 0.5, 3.2 (a constant contraction window from the clamped end).
# The fluid box holds the lumen and two cells around it; its z_hi face lies 0.01 cm past the
# tilted end ring (within two cells, so that ring opens on it), which pokes 0.006 cm either side
# of its plane. The solid's step, 4 us, is 0.85 of its stable limit (the mesh's smallest
# altitude 0.02 cm): 125 substeps a fluid step of 0.5 ms.
scene: coupled_ureter_segment
time: {end: 10 ms, fluid_dt: 0.5 ms, solid_dt: 4e-6 s}
output: {dir: out/coupled_ureter_segment, series_every: 0.5 ms, fields_every: 5 ms}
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
  ib_points: {h: 0.035 cm}   # 5,400 points; at the fluid's 0.02 cm, 16,800 and 3x the cost
  mesh:
    generate: ureter
    resolution: mesh5
    layers: 3
    segment: [0 cm, 3 cm]
    element_size: 0.2 cm
    centerline: ../../configs/geometry/centerline_default.csv
    cross_section: {shape: star, points: 5, lumen_area: 2 mm2, depth: 0.1, outer_radius: 0.25 cm,
                    sampling: lumen_arc_length}   # depth 0.1: ridges the fluid resolves (ch4)
  material: {model: equivalent_strain_table, table: ../../configs/materials/ureter_fung.csv,
             poisson: 0.35, density: 1 g/cm3, damping: 5 P, bulk_strain: volumetric}
  effects:
    - fixed_nodes: {sets: [end_proximal, end_distal], components: xyz}
    - contraction: {name: A, model: time_window, force_per_node: 1200 dyn, window: 0.3 s,
                    speed: 3.5 cm/s, start: 0.4 cm}
    - contact: {modulus: 100 kPa, damping: 0.2}
coupling: {scheme: implicit, substeps: auto, tolerance: 1e-3, relaxation: 0.1, acceleration: aitken}
