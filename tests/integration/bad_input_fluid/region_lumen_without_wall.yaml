# A lumen region on a face no wall's lumen reaches names the entry.
# expect: fluid.boundaries.z_lo.0.region: no lumen meets the face z_lo at a cell centre
time: {end: 1 s, fluid_dt: auto}
fluid:
  density: 1 g/cm3
  viscosity: 1 P
  grid: {cells: [8, 8, 8], lower: [-1 cm, -1 cm, 0], upper: [1 cm, 1 cm, 2 cm]}
  boundaries:
    z_lo: [{region: lumen, pressure: 1 Ba}, {pressure: 0 Ba}]
    z_hi: {pressure: 0 Ba}
    others: no_slip
  effects:
    - rigid_wall: {shape: tube, axis: z, radius: 0.5 cm, span: [0.5 cm, 1.5 cm]}
