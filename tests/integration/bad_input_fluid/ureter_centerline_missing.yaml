# A ureter wall's centre line file that is not there names the key and the file.
# expect: fluid.effects.0.rigid_wall.centerline: 
time: {end: 1 s, fluid_dt: auto}
fluid:
  density: 1 g/cm3
  viscosity: 1 P
  grid: {cells: [8, 8, 8], lower: [-1 cm, -1 cm, 0], upper: [1 cm, 1 cm, 2 cm]}
  boundaries: {others: no_slip}
  effects:
    - rigid_wall: {shape: ureter, centerline: no_such_line.csv}
