# A negative viscosity.
# expect: fluid.viscosity: -0.01 P must be > 0
time: {end: 1 s, fluid_dt: auto}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: -0.01 P
  grid: {cells: [8, 8, 4], lower: [0, 0, 0], upper: [1 cm, 1 cm, 0.5 cm]}
  boundaries: {others: no_slip}
