# The thesis's Domain 4 fluid grid (Table 4.2; tests/bench/README.md, "fluid"): 64 x 448 x 680
# cells in the 0.5 x 4 x 22.5 cm box (x, y, z; errata.md: the box and the cell counts are kept,
# dz = 22.5 / 680 cm), urine-like nu = 0.01 cm2/s, driven from rest by 1 cmH2O at the inlet
# (z_lo) against 0 at the outlet (z_hi), free slip on the sides, the thesis's fluid dt of 1e-4 s.
# No immersed wall: this is the cost of the fluid step alone on the whole grid (thesis: 150 s
# per step on 24 Apocrita processes, 6 s on 32 Archer ones). 5 steps; fluid_bench.py runs it on
# 2 ranks.
scene: domain4
time: {end: 5e-4 s, fluid_dt: 1e-4 s, max_steps: 5}
output: {dir: out/domain4}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: 0.01 P
  viscous: explicit
  grid: {cells: [64, 448, 680], lower: [0, 0, 0], upper: [0.5 cm, 4 cm, 22.5 cm]}
  boundaries:
    z_lo: {pressure: 1 cmH2O}
    z_hi: {pressure: 0 cmH2O}
    others: free_slip
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-6}
