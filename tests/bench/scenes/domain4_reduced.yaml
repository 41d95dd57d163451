# Domain 4 (domain4.yaml) with half its blocks removed, the thesis's "reduced domain" (L.1512;
# errata.md: faces where kept blocks meet removed ones are free slip). Blocks of 64 x 64 x 34
# cells (1 x 7 x 20 of them: large blocks keep the ghost layers and hypre's per-box costs
# small); those whose cells meet the `inside` box are kept, the others are neither stored nor
# solved. The box spans x and y and z up to 11 cm, inside the 10th of the 20 block layers along z
# (each 34 x 22.5 / 680 = 1.125 cm), so exactly 10 layers, half the blocks, are kept. With the outlet's half removed
# the flow meets a free-slip end; the cost of a step is what this scene measures.
scene: domain4_reduced
time: {end: 5e-4 s, fluid_dt: 1e-4 s, max_steps: 5}
output: {dir: out/domain4_reduced}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: 0.01 P
  viscous: explicit
  grid:
    cells: [64, 448, 680]
    lower: [0, 0, 0]
    upper: [0.5 cm, 4 cm, 22.5 cm]
    blocks: {size: [64, 64, 34], inside: {lower: [0, 0, 0], upper: [0.5 cm, 4 cm, 11 cm]}}
  boundaries:
    z_lo: {pressure: 1 cmH2O}
    z_hi: {pressure: 0 cmH2O}
    others: free_slip
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-6}
