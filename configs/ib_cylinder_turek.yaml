# Schäfer & Turek's benchmark 2D-1 (validation.md): a rigid cylinder of points (D = 0.1 cm,
# centre (0.2, 0.2) cm) across a 2.2 x 0.41 cm channel, one cell-pair deep and periodic along z,
# parabolic inflow of peak 0.3 cm/s (mean 0.2, Re = U_mean D / nu = 20), do-nothing outflow
# (p = 0), no slip on the channel walls; the benchmark's numbers in CGS (rho 1 g/cm3, mu
# 0.001 P), so c_D = 5.5795 and dp = 0.1175 Ba. D/h = 16 (dx = D/16, dy = 0.41/66 cm);
# schafer_turek reports the drag and lift coefficients and the front-back pressure difference.
# BoomerAMG for the pressure: PFMG smooths a grid periodic along z by weighted Jacobi (its
# red-black sweep breaks there, struct_pcg_solver.cpp) and took 53 iterations a solve to 1e-8,
# BoomerAMG 10: 35% less time a step at D/h 16 (c_D equal to 1e-11).
scene: ib_cylinder_turek
time: {end: 6 s, fluid_dt: auto, fluid_safety: 0.8, steady_tolerance: 1e-6}
output: {dir: out/ib_cylinder_turek}
fluid:
  ranks: 1
  density: 1 g/cm3
  viscosity: 0.001 P
  viscous: crank_nicolson
  grid: {cells: [352, 66, 2], lower: [0, 0, 0], upper: [2.2 cm, 0.41 cm, 0.0125 cm]}
  boundaries:
    x_lo: {velocity: [0.3 cm/s, 0, 0], profile: parabolic}
    x_hi: {pressure: 0 Ba}
    y_lo: no_slip
    y_hi: no_slip
    z_lo: periodic
    z_hi: periodic
  pressure_solver: {method: boomeramg_pcg, tolerance: 1e-8}
  immersed_boundary: {kernel: peskin_4, tolerance: 1e-4, max_iterations: 50}
  effects:
    - rigid_wall: {shape: cylinder, axis: z, centre: [0.2 cm, 0.2 cm, 0], radius: 0.05 cm}
diagnostics: [schafer_turek]
