# A rigid immersed-boundary pipe (validation.md: Hagen-Poiseuille, Q = pi G R^4 / (8 mu)): a tube
# of points of radius 0.5 cm along z in a box periodic along z, a force density G on the lumen
# only (a pressure gradient that drives the pipe and not the fluid around it), Stokes flow
# (Re 0.016) from rest to t = 1 s (the slowest mode decays as e^-23t). 32 cells across the
# diameter (h = 1/32 cm), the box 5 cells beyond the wall (the kernel reaches 2). ib_pipe_poiseuille reports the lumen's flow rate
# against Hagen-Poiseuille and the slip at the points over the mean speed.
scene: ib_pipe_poiseuille
time: {end: 1 s, fluid_dt: 10 ms}
output: {dir: out/ib_pipe_poiseuille}
fluid:
  ranks: 1
  density: 1 g/cm3
  viscosity: 1 P
  viscous: crank_nicolson
  grid: {cells: [42, 42, 4], lower: [-0.65625 cm, -0.65625 cm, 0], upper: [0.65625 cm, 0.65625 cm, 0.125 cm]}
  boundaries:
    z_lo: periodic
    z_hi: periodic
    others: no_slip
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-10}
  immersed_boundary: {kernel: peskin_4, tolerance: 1e-5, max_iterations: 100}
  effects:
    - rigid_wall: {shape: tube, axis: z, centre: [0, 0, 0], radius: 0.5 cm, lumen_force: [0, 0, 1]}
diagnostics: [ib_pipe_poiseuille]
