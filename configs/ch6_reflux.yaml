# Thesis chapter 6, Table 6.1 (not one of its rows: the run behind Figs 6.6 and 6.7, errata.md): A and B
# both at 3.5 cm/s, dP 0, 1200 dyn, the nonlinear wall; reflux behind A and B at 0.5 s: the whole default ureter (22.5 cm,
# geometry/centerline_default.csv) coupled, its wall as the solid program, the urine as the fluid
# program, one MPMD job (README "The chapter 6 scenes").
#
# What the thesis leaves open, and our choice (errata.md, chapter 6):
# - Contractions: the time-window model of chapter 5 (Eq 5.15 with the errata), Table 5.1's
#   length of 3 cm (window = length / speed), Table 6.1's force per node (Eq 5.1 with Eq 5.41's
#   0.025 cm2). A starts at 1 cm (the proximal part, past the clamped PUJ ring), B at 12 cm (the
#   distal part), both at t = 0 and antegrade (Fig 6.1 places them, nothing gives numbers).
# - Intra-abdominal pressure: on, chapter 5's constant 100 dyn a node (4000 Ba x 0.025 cm2): it
#   holds the sections in place. Without it the clamped soft wall buckles sideways under a
#   contraction (the solid alone, tests/coupled/ureter_segment.yaml's wall: a section's centre
#   drifts 0.52 cm by 0.1 s; with it 0.003 cm). It acts on the wall only: the urine outside the
#   lumen stays at the ambient pressure, the UVJ's.
# - The lumen's openings carry the PUJ and UVJ pressures (`region: lumen` on the solid's end
#   rings), the rest of the inlet and outlet faces and the box's sides the ambient 0 Ba.
# - Urine 1 g/cm3, 0.01 P, initially 0.01 cm/s along the line (6.2); no slip at the wall (the IB).
# - Coupling: implicit, Aitken's relaxation from 0.1 (IQN-ILS diverges on this wall in the first
#   window; plain explicit coupling is unstable: the added mass, README "Explicit or implicit";
#   `--set "coupling={scheme: explicit, robin: 1}"` is stable and about 70x cheaper, README "The
#   Robin condition": ch6_reflux ran to 0.5 s under it in 42 min).
# - Resolution: `coarse` (default): cells of 0.02 x 0.02 x 0.04 cm around the lumen (blocks of 8^3
#   kept where the wall's kernels reach), Mesh 5's section with rings every 0.2 cm, IB points
#   0.035 cm apart. `--set resolution=thesis`: Domain 4 (64 x 448 x 680 over the thesis's
#   0.5 x 4 x 22.5 cm box, dt 1e-4 s) and Mesh 4 (rings every 0.7 cm, Table 4.1).
scene: ch6_reflux
resolution: coarse
resolutions:
  coarse: {}
  thesis: {fluid.grid.cells: [64, 448, 680], fluid.grid.lower: [-0.25 cm, -2 cm, 0],
           fluid.grid.upper: [0.25 cm, 2 cm, 22.5 cm], time.fluid_dt: 1e-4 s,
           solid.mesh.resolution: mesh4, solid.mesh.element_size: 0.7 cm, solid.ib_points.h: 0.0078 cm,
           time.solid_dt: 2.5 us}
time: {end: 1 s, fluid_dt: 0.5 ms, solid_dt: 4 us}
output: {dir: out/ch6_reflux, series_every: 5 ms, fields_every: 50 ms}
fluid:
  ranks: 2
  density: 1 g/cm3
  viscosity: 0.01 P
  viscous: crank_nicolson
  initial: {velocity: [0, 0, 0.01 cm/s]}
  grid:
    cells: [16, 112, 560]
    lower: [-0.16 cm, -1.12 cm, 0]
    upper: [0.16 cm, 1.12 cm, 22.51 cm]
    blocks: {size: [8, 8, 8], around_walls: true}
  boundaries:
    z_lo: [{region: lumen, pressure: 0 Ba}, {pressure: 0 Ba}]
    z_hi: [{region: lumen, pressure: 0 Ba}, {pressure: 0 Ba}]
    others: {pressure: 0 Ba}
  pressure_solver: {method: pfmg_pcg, tolerance: 1e-8}
  immersed_boundary: {kernel: peskin_4, tolerance: 1e-4, max_iterations: 100}
solid:
  threads: 1
  ib_points: {h: 0.035 cm}
  mesh:
    generate: ureter
    resolution: mesh5
    layers: 3
    element_size: 0.2 cm
    centerline: geometry/centerline_default.csv
    cross_section: {shape: star, points: 5, lumen_area: 2 mm2, depth: 0.1, outer_radius: 0.25 cm,
                    sampling: lumen_arc_length}
  material: {model: equivalent_strain_table, table: materials/ureter_fung.csv, poisson: 0.35,
             density: 1 g/cm3, damping: 5 P, bulk_strain: volumetric}
  effects:
    - fixed_nodes: {sets: [end_proximal, end_distal], components: xyz}
    - intra_abdominal_pressure: {law: constant, pressure: 4000 Ba}
    - contraction: {name: A, model: time_window, force_per_node: 1200 dyn, length: 3 cm,
                    speed: 3.5 cm/s, start: 1 cm}
    - contraction: {name: B, model: time_window, force_per_node: 1200 dyn, length: 3 cm,
                    speed: 3.5 cm/s, start: 12 cm}
    - contact: {modulus: 100 kPa, damping: 0.2}
coupling: {scheme: implicit, substeps: auto, tolerance: 1e-3, max_iterations: 50, relaxation: 0.1,
           acceleration: aitken}
diagnostics: [lumen_flow]
