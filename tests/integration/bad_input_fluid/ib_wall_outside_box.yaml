# A wall that does not fit in the fluid box is refused, naming the point.
# expect: rigid_wall: point 0 at
time: {end: 1 s, fluid_dt: auto}
fluid:
  density: 1 g/cm3
  viscosity: 1 P
  viscous: crank_nicolson
  grid: {cells: [8, 8, 4], lower: [-1 cm, -1 cm, 0], upper: [1 cm, 1 cm, 1 cm]}
  boundaries: {z_lo: periodic, z_hi: periodic, others: no_slip}
  effects:
    - rigid_wall: {shape: tube, axis: z, radius: 1.5 cm}
