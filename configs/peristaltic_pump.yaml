# Kinematic peristalsis in a tube (validation.md: Shapiro, Jaffrin & Weinberg 1969): a tube of
# points of radius a [1 + phi sin(2 pi (z - c t) / lambda)] along z, a = 1 mm, lambda / a = 20,
# c = 1 cm/s, Re = rho c a / mu = 0.1 (the semi-implicit viscous step), periodic along z (one
# wavelength), the box walls 4a beyond the crest. `pressure_rise` (the rise per wavelength,
# imposed as a body force on the lumen only) is 0 for free pumping. peristaltic_pumping averages
# the lumen's flow over the run's last period, over pi a^2 c (mean_flow_normalised), beside the
# long-wavelength theory (mean_flow_theory). 6 cells across a, 3 cells' width along the wave (it
# changes over lambda = 40 cells: 60 cells along moved the free flow by 0.4%); 7.5 ms steps keep
# the throat's flow (about 2.2 c at phi 0.4) below Courant 1. 2.25 periods, the last one
# averaged: the first period's mean flow is still 1.2% above the later ones' (measured).
scene: peristaltic_pump
time: {end: 4.5 s, fluid_dt: 7.5 ms}
output: {dir: out/peristaltic_pump}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: 1 P
  viscous: crank_nicolson
  grid: {cells: [68, 68, 40], lower: [-0.566667 cm, -0.566667 cm, 0], upper: [0.566667 cm, 0.566667 cm, 2 cm]}
  boundaries:
    z_lo: periodic
    z_hi: periodic
    others: no_slip
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-8}
  viscous_solver: {tolerance: 1e-8}
  immersed_boundary: {kernel: peskin_4, tolerance: 1e-4, max_iterations: 100}
  effects:
    - prescribed_wall:
        shape: tube
        axis: z
        centre: [0, 0, 1 cm]
        motion: peristaltic_wave
        mean_radius: 1 mm
        amplitude_ratio: 0.4
        wavelength: 2 cm
        speed: 1 cm/s
        pressure_rise: 0 Ba
diagnostics: [peristaltic_pumping]
