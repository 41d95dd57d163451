# expect: must increase strictly
scene: bad_table
time: {solid_dt: auto}
solid:
  threads: 1
  mesh: {generate: tube, around: 8, through: 1, along: 4}
  material: {model: equivalent_strain_table, table: not_increasing.csv, poisson: 0.35, density: 1 g/cm3, damping: 0.2 P}
  effects:
    - fixed_nodes: {sets: [end_lo, end_hi]}
    - external_pressure: {sets: [outer], pressure: 1 Ba}
  solve: {mode: quasi_static}
