# Kinematic peristalsis in a plane channel (validation.md: Shapiro, Jaffrin & Weinberg 1969, the
# plane case): walls of points at y = +-a [1 + phi sin(2 pi (x - c t) / lambda)], a = 1 mm,
# lambda / a = 20, c = 1 cm/s, Re = rho c a / mu = 0.1 (the semi-implicit viscous step), periodic
# along the wave (one wavelength) and across the depth, the box walls 4a beyond the crest.
# peristaltic_pumping averages the lumen's flow (between the moving walls only) over the run's
# last period, per unit depth over 2 a c, against the long-wavelength theory; free pumping here
# (3 phi^2 / (2 + phi^2)), or against the rise per wavelength that `pressure_rise` imposes as a
# body force on the lumen only. 6 cells across a, 100 steps a period (the moving wall's error is
# first order in the step: 21% of the pumped flow at phi 0.2 with 40 steps, 8% with 100), two
# cells deep; the forces come from the conjugate gradient (the default for a moving wall).
# Cells twice as long along the wave as across (60 a wavelength, as the tube's 40): the wall
# changes over all of them, and 120 moved the flow by 0.2-0.9% of theory (phi 0.2: -7.9% against
# -8.1%; 0.6: -2.0% against -2.9%) at 2.3x the time.
scene: peristaltic_channel
time: {end: 4 s, fluid_dt: 20 ms}
output: {dir: out/peristaltic_channel}
fluid:
  ranks: 1
  density: 1 g/cm3
  viscosity: 1 P
  viscous: crank_nicolson
  grid: {cells: [60, 68, 2], lower: [0, -0.566667 cm, 0], upper: [2 cm, 0.566667 cm, 0.0333333 cm]}
  boundaries:
    x_lo: periodic
    x_hi: periodic
    z_lo: periodic
    z_hi: periodic
    others: no_slip
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-8}
  viscous_solver: {tolerance: 1e-8}
  immersed_boundary: {kernel: peskin_4, tolerance: 1e-4, max_iterations: 100}
  effects:
    - prescribed_wall:
        shape: channel
        normal: y
        along: x
        centre: [1 cm, 0, 0.0166667 cm]
        motion: peristaltic_wave
        mean_radius: 1 mm
        amplitude_ratio: 0.4
        wavelength: 2 cm
        speed: 1 cm/s
diagnostics: [peristaltic_pumping]
