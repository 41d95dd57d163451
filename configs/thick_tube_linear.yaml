# Thesis 3.2: the thick-walled tube under external pressure, linear wall (E = 5 kPa, nu = 0.35).
# Clamped ends as in the thesis (L.1158). One key makes them axially free (the end nodes keep
# x and y, end_lo also z): --set solid.effects.0.fixed_nodes.components=xy
# Loads of Table 3.1/3.3: --set solid.effects.2.external_pressure.pressure=3750Ba (sweep:
# configs/sweeps/tube_pressures.yaml). The thesis's per-node variant: variant: radial_nodal_forces.
scene: thick_tube_linear
time: {solid_dt: auto, safety: 0.9}
output: {dir: out/thick_tube_linear}
solid:
  threads: 2
  mesh: {generate: tube, inner_radius: 0.2 cm, outer_radius: 0.3 cm, length: 8 cm,
         around: 32, through: 3, along: 80}
  # The thesis gives no wall density or damping (errata.md): 1 g/cm3 (soft tissue); the damping
  # viscosity 0.2 P damps the highest mesh modes (xi ~ 0.1 at the smallest element) and is
  # invisible at equilibrium.
  material: {model: linear, young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 0.2 P}
  effects:
    - fixed_nodes: {sets: [end_lo, end_hi], components: xyz}
    - fixed_nodes: {sets: [end_lo], components: z}
    - external_pressure: {sets: [outer], pressure: 2500 Ba}
  solve: {mode: quasi_static, ramp: 5 ms, force_tolerance: 1e-6}
