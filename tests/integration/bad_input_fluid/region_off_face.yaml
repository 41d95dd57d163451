# A region centre off the plane of its face.
# expect: fluid.boundaries.x_lo.0.region.disc.centre: x = 0.5 cm is off the face x_lo
time: {end: 1 s, fluid_dt: auto}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: 0.01 P
  grid: {cells: [8, 8, 4], lower: [0, 0, 0], upper: [1 cm, 1 cm, 0.5 cm]}
  boundaries:
    x_lo: [{region: {disc: {centre: [0.5 cm, 0.5 cm, 0.25 cm], radius: 0.1 cm}}, pressure: 10 Ba}, {pressure: 0 Ba}]
    x_hi: {pressure: 0 Ba}
    others: no_slip
