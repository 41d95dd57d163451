# expect: materail
scene: bad_unknown_key
time: {solid_dt: auto}
solid:
  threads: 1
  mesh: {generate: tube, around: 8, through: 1, along: 4}
  materail: {model: linear, young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 0.2 P}
  effects:
    - fixed_nodes: {sets: [end_lo, end_hi]}
    - external_pressure: {sets: [outer], pressure: 1 Ba}
  solve: {mode: quasi_static}
