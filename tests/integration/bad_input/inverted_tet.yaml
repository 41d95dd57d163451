# expect: is inverted
scene: bad_inverted
time: {solid_dt: auto}
solid:
  threads: 1
  mesh: {file: inverted_tet.msh}
  material: {model: linear, young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 0.2 P}
  effects:
    - fixed_nodes: {sets: [base]}
    - external_pressure: {sets: [base], pressure: 1 Ba}
  solve: {mode: quasi_static}
