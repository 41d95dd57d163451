# expect: solid.effects.0.intra_abdominal_pressure.smoothing: only applies with law: constant
scene: bad_iap_smoothing_with_spring
time: {solid_dt: auto, end: 1 ms}
solid:
  threads: 1
  mesh: {generate: tube, around: 8, through: 1, along: 4}
  material: {model: linear, young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 0.2 P}
  effects:
    - intra_abdominal_pressure: {law: spring, smoothing: 0.01 cm}
  solve: {mode: dynamic}
