# The half distribution spreads each point's force to its wall's side only, so spreading is no
# longer interpolation's adjoint, and hypre's CG on the forcing equations needs it: refused.
# expect: fluid.immersed_boundary.distribution: half spreads each point's force to its wall's side only
time: {end: 1 s, fluid_dt: auto}
fluid:
  density: 1 g/cm3
  viscosity: 1 P
  viscous: crank_nicolson
  grid: {cells: [16, 16, 8], lower: [-1 cm, -1 cm, 0], upper: [1 cm, 1 cm, 1 cm]}
  boundaries: {z_lo: periodic, z_hi: periodic, others: no_slip}
  immersed_boundary: {method: conjugate_gradient, distribution: half}
  effects:
    - rigid_wall: {shape: tube, axis: z, radius: 0.5 cm}
