# IB points further apart than a fluid cell let the fluid through between them: refused.
# expect: fluid.effects.0.rigid_wall.spacing: 0.2 cm puts the points more than a fluid cell
time: {end: 1 s, fluid_dt: auto}
fluid:
  density: 1 g/cm3
  viscosity: 1 P
  viscous: crank_nicolson
  grid: {cells: [16, 16, 8], lower: [-1 cm, -1 cm, 0], upper: [1 cm, 1 cm, 1 cm]}
  boundaries: {z_lo: periodic, z_hi: periodic, others: no_slip}
  effects:
    - rigid_wall: {shape: tube, axis: z, radius: 0.5 cm, spacing: 2 mm}
