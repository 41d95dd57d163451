# Plane Poiseuille flow (validation.md): no-slip plates at y = 0 and y = H = 1 cm, driven from rest
# by 8 Ba across 1 cm of x (pressure inlet and outlet), z periodic. With mu = 1 P the centre
# velocity is G H^2 / (8 mu) = 1 cm/s (Re 1). plane_poiseuille reports the velocity error against
# the exact parabola, from the scene's own pressures, viscosity and plate spacing, and the
# (h / H)^2 that the wall treatment predicts for it (fluid/boundary_conditions.hpp).
scene: poiseuille_channel
time: {end: 30 s, fluid_dt: 10 ms, steady_tolerance: 1e-13}
output: {dir: out/poiseuille_channel}
fluid:
  ranks: 1
  density: 1 g/cm3
  viscosity: 1 P
  viscous: crank_nicolson
  grid: {cells: [4, 16, 2], lower: [0, 0, 0], upper: [1 cm, 1 cm, 0.25 cm]}
  boundaries:
    x_lo: {pressure: 8 Ba}
    x_hi: {pressure: 0 Ba}
    y_lo: no_slip
    y_hi: no_slip
    z_lo: periodic
    z_hi: periodic
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-12}
  flow_rates: [{name: outlet, normal: x, at: 1 cm}]
diagnostics: [plane_poiseuille]
