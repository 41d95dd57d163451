# Helmholtz solver settings for a step that solves none.
# expect: fluid.viscous_solver: only with fluid.viscous: crank_nicolson
time: {end: 1 s, fluid_dt: auto}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: 0.01 P
  viscous: explicit
  viscous_solver: {tolerance: 1e-5}
  grid: {cells: [8, 8, 4], lower: [0, 0, 0], upper: [1 cm, 1 cm, 0.5 cm]}
  boundaries: {others: no_slip}
