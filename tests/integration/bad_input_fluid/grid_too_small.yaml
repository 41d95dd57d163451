# 2 ranks cannot split 2 cells of x into parts of at least 2.
# expect: fluid.grid.cells: 2 cells in direction x cannot be split over 2 ranks
time: {end: 1 s, fluid_dt: auto}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: 0.01 P
  grid: {cells: [2, 2, 2], lower: [0, 0, 0], upper: [1 cm, 1 cm, 0.5 cm]}
  boundaries: {others: no_slip}
