# The coupled tube of configs/coupled_tube.yaml at half its resolution (the lumen 5 fluid cells
# across its radius), for the coupler's mechanics: conservation, repeatability, failures.
scene: coupled_small_tube
time: {end: 0.5 ms, fluid_dt: 0.1 ms, solid_dt: auto}
output: {dir: out/coupled_small_tube}
fluid:
  ranks: 1
  density: 1 g/cm3
  viscosity: 10 P
  viscous: crank_nicolson
  grid: {cells: [20, 20, 20], lower: [-0.2 cm, -0.2 cm, 0], upper: [0.2 cm, 0.2 cm, 0.4 cm]}
  boundaries:
    z_lo: [{region: {disc: {centre: [0, 0, 0], radius: 0.1 cm}}, pressure: 10 Ba}, {pressure: 0 Ba}]
    z_hi: [{region: {disc: {centre: [0, 0, 0.4 cm], radius: 0.1 cm}}, pressure: 10 Ba}, {pressure: 0 Ba}]
    others: no_slip
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-10}
  immersed_boundary: {kernel: peskin_4, tolerance: 1e-5, max_iterations: 100}
solid:
  threads: 1
  mesh: {generate: tube, inner_radius: 0.1 cm, outer_radius: 0.15 cm, length: 0.4 cm,
         around: 16, through: 2, along: 8}
  material: {model: linear, young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 0.2 P}
  effects:
    - fixed_nodes: {sets: [end_lo, end_hi], components: xyz}
coupling: {scheme: implicit, substeps: auto, tolerance: 1e-3, max_iterations: 30}
