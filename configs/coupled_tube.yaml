# The coupled elastic tube (issue 6, test 1; tests/coupled/check_elastic_tube.py): still fluid in
# and around a short tube of the linear ureter wall (E = 5 kPa, nu 0.35), clamped at both ends.
# At t = 0 the lumen's openings on both end faces are raised 10 Ba above the ambient 0 (the rest
# of those faces, and the side faces, so the fluid outside escapes freely), the wall dilates and
# urine enters through the openings until the wall holds the difference, as the solid alone does
# under 10 Ba on its lumen (tests/coupled/tube_solid_alone.yaml). The lumen radius is 10 fluid
# cells. Syrup-viscous (10 P), so the filling (R_hyd C, about 0.1 s) is slow against the wall's
# own ringing (about 2 ms); the wall has the fluid's density, so the coupling is implicit.
scene: coupled_tube
time: {end: 80 ms, fluid_dt: 0.5 ms, solid_dt: auto}
output: {dir: out/coupled_tube, series_every: 0.5 ms}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: 10 P
  viscous: crank_nicolson
  grid: {cells: [40, 40, 40], lower: [-0.2 cm, -0.2 cm, 0], upper: [0.2 cm, 0.2 cm, 0.4 cm]}
  boundaries:
    z_lo: [{region: {disc: {centre: [0, 0, 0], radius: 0.1 cm}}, pressure: 10 Ba}, {pressure: 0 Ba}]
    z_hi: [{region: {disc: {centre: [0, 0, 0.4 cm], radius: 0.1 cm}}, pressure: 10 Ba}, {pressure: 0 Ba}]
    others: {pressure: 0 Ba}
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-10}
  immersed_boundary: {kernel: peskin_4, tolerance: 1e-5, max_iterations: 100}
  flow_rates:
    - {name: opening_lo, normal: z, at: 0, within: {centre: [0, 0, 0], radius: 0.1 cm}}
    - {name: opening_hi, normal: z, at: 0.4 cm, within: {centre: [0, 0, 0.4 cm], radius: 0.1 cm}}
    # the lumen's sections two cells inside the openings (check_elastic_tube.py says why)
    - {name: lumen_lo, normal: z, at: 0.02 cm, within: {centre: [0, 0, 0.02 cm], radius: 0.1 cm}}
    - {name: lumen_hi, normal: z, at: 0.38 cm, within: {centre: [0, 0, 0.38 cm], radius: 0.1 cm}}
solid:
  threads: 1
  mesh: {generate: tube, inner_radius: 0.1 cm, outer_radius: 0.15 cm, length: 0.4 cm,
         around: 32, through: 2, along: 16}
  material: {model: linear, young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 0.2 P}
  effects:
    - fixed_nodes: {sets: [end_lo, end_hi], components: xyz}
coupling: {scheme: implicit, substeps: auto, tolerance: 1e-3}
