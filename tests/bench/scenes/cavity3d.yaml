# The 3D lid-driven cavity of the fluid benchmark (tests/bench/README.md, "fluid"): the unit cube,
# the lid on y_hi moving at 1 cm/s in x, nu = 0.01 cm2/s (Re 100), no-slip elsewhere, from rest.
# It mirrors ../shared/peers/openfoam/cavity3d.sh (icoFoam). fluid_bench.py sets the grid, the
# step, the viscous scheme, the pressure method and time.max_steps with --set.
scene: cavity3d
time: {end: 1000 s, fluid_dt: 7.8125e-3 s, max_steps: 10}
output: {dir: out/cavity3d}
fluid:
  ranks: 1
  density: 1 g/cm3
  viscosity: 0.01 P
  viscous: explicit
  grid: {cells: [64, 64, 64], lower: [0, 0, 0], upper: [1 cm, 1 cm, 1 cm]}
  boundaries:
    y_hi: {no_slip: [1 cm/s, 0, 0]}
    others: no_slip
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-6}
