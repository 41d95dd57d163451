# A rigid immersed-boundary tube driven through its openings (validation.md: Hagen-Poiseuille,
# u_max = G R^2 / (4 mu), Q = pi G R^4 / (8 mu), G = dp / L): 1 Ba on the lumen's opening at the
# inlet (`region: lumen`), 0 on the rest of that face and on the whole outlet, so the wall holds
# the pressure difference between the lumen and the fluid around it, as the ureter's does. The
# tube of radius 0.5 cm along z fills the box's length (2 cm), 16 cells across the diameter, the
# box 5 cells beyond the wall; Stokes flow (Re 0.03) from rest to t = 0.5 s (the slowest mode
# decays as e^-23t). lumen_flow reports the centre line's maximum, the section flow and mean,
# the pressure gradient on the line and the reflux.
scene: ib_tube_opening
time: {end: 0.5 s, fluid_dt: 20 ms}
output: {dir: out/ib_tube_opening}
fluid:
  ranks: 1
  density: 1 g/cm3
  viscosity: 1 P
  viscous: crank_nicolson
  grid: {cells: [26, 26, 32], lower: [-0.8125 cm, -0.8125 cm, 0], upper: [0.8125 cm, 0.8125 cm, 2 cm]}
  boundaries:
    z_lo: [{region: lumen, pressure: 1 Ba}, {pressure: 0 Ba}]
    z_hi: {pressure: 0 Ba}
    others: no_slip
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-10}
  immersed_boundary: {kernel: peskin_4, tolerance: 1e-5, max_iterations: 100}
  effects:
    - rigid_wall: {shape: tube, axis: z, centre: [0, 0, 0], radius: 0.5 cm}
diagnostics: [lumen_flow]
