# A wall whose points move more than a cell a step outruns the kernel: the step is refused with
# the limit quoted (its fastest point: a phi 2 pi c / lambda = 0.1 x 0.5 x 2 pi x 10 / 1 cm/s).
# expect: time.fluid_dt: 0.1 s moves the wall
time: {end: 1 s, fluid_dt: 0.1 s}
fluid:
  density: 1 g/cm3
  viscosity: 1 P
  viscous: crank_nicolson
  grid: {cells: [16, 16, 2], lower: [0, -0.5 cm, 0], upper: [1 cm, 0.5 cm, 0.125 cm]}
  boundaries: {x_lo: periodic, x_hi: periodic, z_lo: periodic, z_hi: periodic, others: no_slip}
  effects:
    - prescribed_wall: {shape: channel, normal: y, along: x, centre: [0.5 cm, 0, 0], motion: peristaltic_wave,
                        mean_radius: 1 mm, amplitude_ratio: 0.5, wavelength: 1 cm, speed: 10 cm/s}
