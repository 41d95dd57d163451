# A misspelt effect name lists the accepted ones.
# expect: unknown fluid effect 'rigid_walls'; accepted: rigid_wall, prescribed_wall
time: {end: 1 s, fluid_dt: auto}
fluid:
  density: 1 g/cm3
  viscosity: 1 P
  grid: {cells: [8, 8, 4], lower: [-1 cm, -1 cm, 0], upper: [1 cm, 1 cm, 1 cm]}
  boundaries: {z_lo: periodic, z_hi: periodic, others: no_slip}
  effects:
    - rigid_walls: {shape: tube, axis: z, radius: 0.5 cm}
