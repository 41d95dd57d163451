# expect: solid.solve.mass_scaling.modulus: -50000 Ba must be > 0
scene: mass_scaling_modulus
time: {end: 1 ms, solid_dt: auto}
solid:
  threads: 1
  mesh: {generate: tube, around: 8, through: 1, along: 4}
  material: {model: linear, young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 0.2 P}
  effects:
    - fixed_nodes: {sets: [end_lo, end_hi]}
    - external_pressure: {sets: [outer], pressure: 1 Ba}
  solve: {mode: dynamic, mass_scaling: {dt: 1e-5 s, modulus: -5 kPa}}
