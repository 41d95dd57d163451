# Thesis 3.3: the thick-walled tube with the nonlinear ureter wall: the secant shear modulus
# against equivalent strain (Eq 3.24) from configs/materials/ureter_fung.csv (Fung's law
# calibrated against chapter 3; see configs/materials/README.md). Otherwise as
# thick_tube_linear.yaml: clamped ends, external follower pressure.
scene: thick_tube_nonlinear
time: {solid_dt: auto, safety: 0.9}
output: {dir: out/thick_tube_nonlinear}
solid:
  threads: 2
  mesh: {generate: tube, inner_radius: 0.2 cm, outer_radius: 0.3 cm, length: 8 cm,
         around: 32, through: 3, along: 80}
  material: {model: equivalent_strain_table, table: materials/ureter_fung.csv, poisson: 0.35,
             density: 1 g/cm3, damping: 0.2 P}
  effects:
    - fixed_nodes: {sets: [end_lo, end_hi], components: xyz}
    - fixed_nodes: {sets: [end_lo], components: z}
    - external_pressure: {sets: [outer], pressure: 2500 Ba}
  solve: {mode: quasi_static, ramp: 5 ms, force_tolerance: 1e-6}
