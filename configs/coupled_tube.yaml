# The coupled elastic tube (issue 6, test 1): still fluid inside and around a short tube of the
# linear ureter wall (E = 5 kPa, nu 0.35), clamped at both ends; the lumen's openings on both end
# faces are raised to 10 Ba above the ambient 0 on the rest of those faces, so the wall dilates
# and fluid enters through the openings until the wall holds the difference. The lumen radius is
# 10 fluid cells. The fluid is viscous (10 P) so the filling is slow against the wall's own
# ringing; the solid is the fluid's density.
scene: coupled_tube
time: {end: 10 ms, fluid_dt: 0.1 ms, solid_dt: auto}
output: {dir: out/coupled_tube, series_every: 0.5 ms}
fluid:
  ranks: 1
  density: 1 g/cm3
  viscosity: 10 P
  viscous: crank_nicolson
  grid: {cells: [40, 40, 40], lower: [-0.2 cm, -0.2 cm, 0], upper: [0.2 cm, 0.2 cm, 0.4 cm]}
  boundaries:
    z_lo: [{region: {disc: {centre: [0, 0, 0], radius: 0.1 cm}}, pressure: 10 Ba}, {pressure: 0 Ba}]
    z_hi: [{region: {disc: {centre: [0, 0, 0.4 cm], radius: 0.1 cm}}, pressure: 10 Ba}, {pressure: 0 Ba}]
    others: no_slip
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-8}
  immersed_boundary: {kernel: peskin_4, tolerance: 1e-5, max_iterations: 100}
solid:
  threads: 1
  mesh: {generate: tube, inner_radius: 0.1 cm, outer_radius: 0.15 cm, length: 0.4 cm,
         around: 32, through: 2, along: 16}
  material: {model: linear, young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 0.2 P}
  effects:
    - fixed_nodes: {sets: [end_lo, end_hi], components: xyz}
coupling: {scheme: implicit, substeps: auto, tolerance: 1e-3}
