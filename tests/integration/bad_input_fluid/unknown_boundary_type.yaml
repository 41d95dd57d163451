# A typo in a boundary type.
# expect: fluid.boundaries.y_hi: 'no_slap' is not a boundary type; did you mean 'no_slip'?
time: {end: 1 s, fluid_dt: auto}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: 0.01 P
  grid: {cells: [8, 8, 4], lower: [0, 0, 0], upper: [1 cm, 1 cm, 0.5 cm]}
  boundaries: {y_hi: no_slap, others: no_slip}
