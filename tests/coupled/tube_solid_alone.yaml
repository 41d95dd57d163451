# The wall of configs/coupled_tube.yaml alone under the coupled run's load: 10 Ba on its lumen,
# at equilibrium (dynamic relaxation). Its lumen's volume change over the pressure is the
# compliance C of test 1; per ring, the compliance along the tube.
scene: tube_solid_alone
time: {solid_dt: auto}
output: {dir: out/tube_solid_alone}
solid:
  threads: 1
  mesh: {generate: tube, inner_radius: 0.1 cm, outer_radius: 0.15 cm, length: 0.4 cm,
         around: 32, through: 2, along: 16}
  material: {model: linear, young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 0.2 P}
  effects:
    - fixed_nodes: {sets: [end_lo, end_hi], components: xyz}
    - external_pressure: {sets: [inner], pressure: 10 Ba}
  solve: {mode: quasi_static, ramp: 2 ms, force_tolerance: 1e-8}
