# A rigid immersed-boundary square duct (validation.md: White Eq 3-48, Q = 0.0351443 G s^4 / mu):
# a duct of points of side 1 cm along z in a box periodic along z, a force density G on the
# lumen only, Stokes flow from rest to t = 1 s (the slowest mode decays as e^-20t). 32 cells
# across the side, the box 5 cells beyond the wall. ib_square_duct reports the lumen's flow rate
# against the series and the slip at the points over the mean speed.
scene: ib_duct
time: {end: 1 s, fluid_dt: 10 ms}
output: {dir: out/ib_duct}
fluid:
  ranks: 1
  density: 1 g/cm3
  viscosity: 1 P
  viscous: crank_nicolson
  grid: {cells: [42, 42, 4], lower: [-0.65625 cm, -0.65625 cm, 0], upper: [0.65625 cm, 0.65625 cm, 0.125 cm]}
  boundaries:
    z_lo: periodic
    z_hi: periodic
    others: no_slip
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-10}
  immersed_boundary: {kernel: peskin_4, tolerance: 1e-5, max_iterations: 100}
  effects:
    - rigid_wall: {shape: duct, axis: z, centre: [0, 0, 0], side: 1 cm, lumen_force: [0, 0, 1]}
diagnostics: [ib_square_duct]
