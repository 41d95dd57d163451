# expect: unknown unit 'kpa'
scene: bad_unit
time: {solid_dt: auto}
solid:
  threads: 1
  mesh: {generate: tube, around: 8, through: 1, along: 4}
  material: {model: linear, young: 5 kpa, poisson: 0.35, density: 1 g/cm3, damping: 0.2 P}
  effects:
    - fixed_nodes: {sets: [end_lo, end_hi]}
    - external_pressure: {sets: [outer], pressure: 1 Ba}
  solve: {mode: quasi_static}
