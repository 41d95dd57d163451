# The thesis's thick-walled tube (3.2) of the linear ureter wall, clamped at both
# ends, struck by a sudden external pressure of 2500 Ba (Table 3.1's first load) ramped over 2 ms.
# The wall rings in its breathing mode and the damping of Eq 2.45 brings it to rest. Open
# out/tube_struck/fields.xdmf in ParaView (displacement, von Mises, equivalent strain over time).
scene: tube_struck
time: {end: 60 ms, solid_dt: auto}
output: {dir: out/tube_struck, fields_every: 5 ms, series_every: 0.5 ms}
solid:
  threads: 2
  mesh: {generate: tube, inner_radius: 0.2 cm, outer_radius: 0.3 cm, length: 8 cm,
         around: 32, through: 3, along: 80}
  material: {model: linear, young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 1 P}
  effects:
    - fixed_nodes: {sets: [end_lo, end_hi], components: xyz}
    - external_pressure: {sets: [outer], pressure: 2500 Ba, ramp: 2 ms}
