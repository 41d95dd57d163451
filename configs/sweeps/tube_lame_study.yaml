# Solution verification of the solid: the clamped tube at 1 Ba (where geometric nonlinearity is
# below 1e-4) over four meshes refined together by ~1.4 in each direction; the exact value is
# the plane-strain Lame displacement of the outer surface (validation.md):
# u = (1+nu)/E [(1-2nu)(-Po ro^2)/A ro - Po ri^2 ro^2/(A ro)] = -1.0854e-5 cm.
sweep: tube_lame_study
base: ../thick_tube_linear.yaml
set: {solid.effects.2.external_pressure.pressure: 1 Ba, solid.mesh.length: 2 cm}
study:
  keys: [solid.mesh.around, solid.mesh.through, solid.mesh.along]
  levels: [[12, 1, 7], [17, 2, 10], [24, 3, 14], [34, 4, 20]]
  ratio_key: solid.mesh.around
  size_is: count
  exact: {outer_radial_displacement_mid: -1.0854e-5}
results: [outer_radial_displacement_mid, max_von_mises]
