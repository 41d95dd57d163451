# The explicit viscous step is limited to 1 / (4 nu sum 1/h^2).
# expect: time.fluid_dt: 1 s is above the stable limit
time: {end: 1 s, fluid_dt: 1 s}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: 0.01 P
  grid: {cells: [8, 8, 4], lower: [0, 0, 0], upper: [1 cm, 1 cm, 0.5 cm]}
  boundaries: {others: no_slip}
