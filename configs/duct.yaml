# Flow in a square duct (validation.md; White, Viscous Fluid Flow, Eq 3-48): no-slip walls in y
# and z around a 1 cm square, driven from rest by 8 Ba across 1 cm of x. square_duct reports the
# flow rate through the middle plane against the series solution Q = 0.0351443 G s^4 / mu, from
# the scene's own pressures, viscosity and side. The step (4 ms) balances Crank-Nicolson's damping of
# the slowest and the stiffest modes, so the steady state comes in a few hundred steps.
scene: duct
time: {end: 30 s, fluid_dt: 4 ms, steady_tolerance: 1e-9}
output: {dir: out/duct}
fluid:
  ranks: 1
  density: 1 g/cm3
  viscosity: 1 P
  viscous: crank_nicolson
  grid: {cells: [4, 32, 32], lower: [0, 0, 0], upper: [1 cm, 1 cm, 1 cm]}
  boundaries:
    x_lo: {pressure: 8 Ba}
    x_hi: {pressure: 0 Ba}
    others: no_slip
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-12}
diagnostics: [square_duct]
