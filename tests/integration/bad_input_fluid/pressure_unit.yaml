# A unit of the wrong kind.
# expect: fluid.boundaries.x_lo.pressure
time: {end: 1 s, fluid_dt: auto}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: 0.01 P
  grid: {cells: [8, 8, 4], lower: [0, 0, 0], upper: [1 cm, 1 cm, 0.5 cm]}
  boundaries: {x_lo: {pressure: 3 cm}, x_hi: {pressure: 0 Ba}, others: no_slip}
