# Periodic on one face only.
# expect: fluid.boundaries.z_hi: z_lo is periodic, so z_hi must be periodic too
time: {end: 1 s, fluid_dt: auto}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: 0.01 P
  grid: {cells: [8, 8, 4], lower: [0, 0, 0], upper: [1 cm, 1 cm, 0.5 cm]}
  boundaries: {z_lo: periodic, others: no_slip}
