# expect: solid.effects.1.contraction.window: window and length both set the window; give one
scene: bad_contraction_window_and_length
time: {solid_dt: auto, end: 1 ms}
solid:
  threads: 1
  mesh: {generate: tube, around: 8, through: 1, along: 4}
  material: {model: linear, young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 0.2 P}
  effects:
    - fixed_nodes: {sets: [end_lo, end_hi]}
    - contraction: {model: time_window, pressure: 1000 Ba, window: 2.3 s, length: 3 cm}
  solve: {mode: dynamic}
