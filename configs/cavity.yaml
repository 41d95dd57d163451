# Lid-driven cavity at Re 100 (Ghia, Ghia & Shin 1982): the unit square in (x, y), the lid on y_hi
# moving at 1 cm/s in x, nu = 0.01 cm2/s; z is periodic (the 2D case in a 3D code). Run to a
# steady state; ghia_cavity reports the centre-line velocities' largest difference from the
# published tables, as fractions of the lid speed.
scene: cavity
time: {end: 60 s, fluid_dt: auto, steady_tolerance: 1e-6}
output: {dir: out/cavity, fields_every: 10 s}
fluid:
  ranks: 1
  density: 1 g/cm3
  viscosity: 0.01 P
  viscous: crank_nicolson   # the explicit step would be held to a third of this one by viscosity
  grid: {cells: [64, 64, 2], lower: [0, 0, 0], upper: [1 cm, 1 cm, 0.03125 cm]}
  boundaries:
    y_hi: {no_slip: [1 cm/s, 0, 0]}
    z_lo: periodic
    z_hi: periodic
    others: no_slip
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-10}
diagnostics: [ghia_cavity]
