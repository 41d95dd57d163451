# PFMG smoothing sweeps beyond what is accepted.
# expect: fluid.pressure_solver.relax_sweeps: 0 must lie in 1..8
time: {end: 1 s, fluid_dt: auto}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: 0.01 P
  grid: {cells: [8, 8, 4], lower: [0, 0, 0], upper: [1 cm, 1 cm, 0.5 cm]}
  boundaries: {others: no_slip}
  pressure_solver: {relax_sweeps: 0}
