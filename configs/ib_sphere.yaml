# A rigid sphere of IB points in a uniform stream (validation.md: the standard drag curve of
# Clift, Grace & Weber). d = 1 cm, U = 1 cm/s, rho = 1 g/cm3, so Re = 1 / mu: mu = 0.05 P is
# Re 20 (c_D 2.73 unbounded), 0.01 P is Re 100 (1.09). The box: 3 d upstream, 8 d downstream (the
# Re 100 wake is about 2 d long), 6 d across with free-slip sides (blockage d / W = 1/6; a wall
# there would add its boundary layer's displacement); d / h = 8. The drag a finite box gives is
# above the unbounded one: tests/bench's ib study runs W = 4, 6 and 8 d at Re 20 and 100 and
# shows the trend (./run bench ib). Steady by about 10 d / U.
scene: ib_sphere
time: {end: 12 s, fluid_dt: auto, fluid_safety: 0.5, steady_tolerance: 1e-5}
output: {dir: out/ib_sphere}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: 0.05 P
  viscous: crank_nicolson
  grid: {cells: [88, 48, 48], lower: [-3 cm, -3 cm, -3 cm], upper: [8 cm, 3 cm, 3 cm]}
  boundaries:
    x_lo: {velocity: [1 cm/s, 0, 0]}
    x_hi: {pressure: 0 Ba}
    others: free_slip
  immersed_boundary: {kernel: peskin_4, tolerance: 1e-4, max_iterations: 50}
  effects:
    - rigid_wall: {shape: sphere, centre: [0, 0, 0], radius: 0.5 cm}
diagnostics: [sphere_drag]
