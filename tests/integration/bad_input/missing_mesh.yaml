# expect: not found
scene: bad_missing_mesh
time: {solid_dt: auto}
solid:
  threads: 1
  mesh: {file: no_such_mesh.msh}
  material: {model: linear, young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 0.2 P}
  effects:
    - fixed_nodes: {sets: [end_lo, end_hi]}
    - external_pressure: {sets: [outer], pressure: 1 Ba}
  solve: {mode: quasi_static}
