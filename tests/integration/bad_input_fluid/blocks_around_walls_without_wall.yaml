# A reduced domain derived from walls needs a wall.
# expect: fluid.grid.blocks: around_walls needs a wall under fluid.effects
time: {end: 1 s, fluid_dt: auto}
fluid:
  density: 1 g/cm3
  viscosity: 1 P
  grid:
    cells: [8, 8, 8]
    lower: [-1 cm, -1 cm, 0]
    upper: [1 cm, 1 cm, 2 cm]
    blocks: {size: [4, 4, 4], around_walls: true}
  boundaries: {others: no_slip}
