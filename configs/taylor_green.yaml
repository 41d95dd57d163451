# The Taylor-Green vortex (validation.md): an exact decaying solution of the Navier-Stokes
# equations in a periodic box of side 2 pi / k, here k = 1 cm^-1 in (x, y), z periodic and two
# cells thick. U = 1 cm/s, nu = 0.01 cm2/s (Re = U / (k nu) = 100). taylor_green reports the
# velocity error at time.end against U F(t), F = exp(-2 nu k^2 t), from the scene's own viscosity
# and box. A refinement sweep halves h and dt together: tests/integration/fluid_verification_test.
scene: taylor_green
time: {end: 1 s, fluid_dt: 0.1 s}
output: {dir: out/taylor_green}
fluid:
  ranks: 1
  density: 1 g/cm3
  viscosity: 0.01 P
  grid: {cells: [16, 16, 2], lower: [0, 0, 0], upper: [6.283185307179586 cm, 6.283185307179586 cm, 0.4 cm]}
  boundaries: {others: periodic}
  initial: {taylor_green: {amplitude: 1 cm/s}}
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-12}
diagnostics: [taylor_green]
