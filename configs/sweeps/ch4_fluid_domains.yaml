# Thesis 4.3 (Table 4.2, Fig 4.9): the fluid-domain refinement study on the rigid ureter lumen of
# ch4_fluid_domain.yaml (1 cmH2O on the lumen's opening, outflow outlet, no contraction), Domains
# 1-7: the box's cell counts of Table 4.2 (dz = 22.5 cm / nz, errata.md) and the reduced domain
# around the lumen. The centre line's largest speed, the lumen's flow rate and the cost per step
# (sweep.csv's wall seconds, each case's cost.seconds_per_step) at one common simulated time,
# 0.01 s. One step for every domain, 1e-4 s (Table 4.2 shrinks it to 1e-5 and 1e-6 s for
# Domains 5-7): the viscous step is Crank-Nicolson (no viscous limit) and the convective limit
# stays above 4e-4 s, so a smaller step would only add time error to a study of the grid, and
# 10x-100x to its cost (the thesis compared after 1000 steps of each domain's own step,
# errata.md, which are not one instant). The thesis saw the velocity rise from Domain 1 to 5 and
# settle from Domain 4 on.
# Run: ./run sweep configs/sweeps/ch4_fluid_domains.yaml   (hours on 2 cores: the closing notes
# give the figures and which domains ran)
sweep: ch4_fluid_domains
base: ../ch4_fluid_domain.yaml
set: {time.end: 0.01 s, time.fluid_dt: 1e-4 s, output.series_every: 0.001 s}
cases:
  - {fluid.grid.cells: [32, 224, 480]}
  - {fluid.grid.cells: [32, 224, 448]}
  - {fluid.grid.cells: [64, 448, 480]}
  - {fluid.grid.cells: [64, 448, 680]}
  - {fluid.grid.cells: [64, 448, 960]}
  - {fluid.grid.cells: [128, 768, 640]}
  - {fluid.grid.cells: [128, 768, 960]}
results: [lumen_centre_line_max_velocity, lumen_centre_line_max_at, lumen_flow_rate_middle,
          lumen_flow_rate_min, lumen_flow_rate_max, lumen_bolus_velocity_section_mean]
