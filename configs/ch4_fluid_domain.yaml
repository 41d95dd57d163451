# Thesis 4.3 (Table 4.2, Fig 4.9): one fluid domain of the refinement study. The default ureter's
# rigid lumen (a 5-point star of 2 mm2 swept along geometry/centerline_default.csv, rings every
# 0.7 cm, 30 points around: the solid's mesh 4 lumen) in the thesis's box, 0.5 x 4 x 22.5 cm;
# 1 cmH2O on the lumen's opening at the inlet (z_lo), 0 on its opening at the outlet (the
# outflow); the rest of both faces is the wall's end (no slip), and the fluid outside the lumen,
# which stands for the wall's tissue, is held at rest by a drag (outside_drag, wall.hpp):
# without it the IB wall's slip lets the flow bypass the lumen through the fluid around it
# (Domain 1 at 2 ms: the lumen's flow 12x lower mid-way than at its ends; the drag 3 cells out,
# 2.6x; at the wall, 7% along 23 cm). At the wall it also narrows the lumen: the 2 cm straight
# lumen of the tests (Stokes) carries 0.0042 cm3/s with it, 0.0069 without, 0.0073 exact (a
# finite-difference solve of the star's section). No contraction. Urine:
# 1 g/cm3, 0.01 P (thesis 6.2). The grid is Domain 1's (32 x 224 x 480); ch4_fluid_domains.yaml
# sweeps the domains over it. Only the blocks the lumen's kernels reach are kept (the thesis kept
# 213 of 413). The centre-line maximum velocity (the thesis's mesh-independence variable) is
# compared at one common simulated time, `time.end`.
# The star's depth is 0.1, not the solid scenes' 0.4: a fold between two lobes is a ridge of wall
# whose tip has the radius r0 (1 - d)^2 / (25 d - 1 + d), 0.039 cm at 0.1 (2.5 cells of Domain 1)
# and 0.003 cm at 0.4, below every grid of Table 4.2: the kernel cannot hold the lumen's pressure
# across a ridge it does not resolve (measured on a 2 cm straight lumen, Stokes: at 0.4 the flow
# falls 5x along it, at 0.1 it stays within 6%, README).
scene: ch4_fluid_domain
time: {end: 0.1 s, fluid_dt: 1e-4 s}
output: {dir: out/ch4_fluid_domain, series_every: 0.01 s}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: 0.01 P
  viscous: crank_nicolson
  grid:
    cells: [32, 224, 480]
    lower: [-0.25 cm, -2 cm, 0]
    upper: [0.25 cm, 2 cm, 22.5 cm]
    blocks: {size: [8, 8, 8], around_walls: true}   # solved by BoomerAMG-CG (the default here)
  boundaries:
    z_lo: [{region: lumen, pressure: 1 cmH2O}, no_slip]
    z_hi: [{region: lumen, pressure: 0 Ba}, no_slip]
    others: free_slip
  pressure_solver: {tolerance: 1e-8}
  immersed_boundary: {kernel: peskin_4, tolerance: 1e-4, max_iterations: 50}
  effects:
    - rigid_wall:
        shape: ureter
        centerline: geometry/centerline_default.csv
        cross_section: {shape: star, points: 5, lumen_area: 2 mm2, depth: 0.1, outer_radius: 0.25 cm,
                        sampling: lumen_arc_length}
        element_size: 0.7 cm
        around: 30
        outside_drag: {relaxation_time: 1e-6 s, offset: 0}
diagnostics: [lumen_flow]
