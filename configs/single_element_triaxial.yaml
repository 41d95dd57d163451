# Thesis 3.3.2, Figs 3.9-3.10: one tetrahedron of the nonlinear wall stretched in three principal
# directions at once: n4 along z, n2 along x, n3 along y (at different rates, so the state is not
# a pure dilatation), n1 fixed. series.csv traces equivalent strain against the modulus used.
scene: single_element_triaxial
time: {end: 4 s, solid_dt: auto}
output: {dir: out/single_element_triaxial, fields_every: 0.5 s, series_every: 0.05 s}
solid:
  threads: 1
  mesh: {file: meshes/single_tet.msh}
  material: {model: equivalent_strain_table, table: materials/ureter_fung.csv, poisson: 0.35,
             density: 1 g/cm3, damping: 0.2 P}
  effects:
    - fixed_nodes: {sets: [n1]}
    - fixed_nodes: {sets: [n2], components: yz}
    - fixed_nodes: {sets: [n3], components: xz}
    - fixed_nodes: {sets: [n4], components: xy}
    - prescribed_motion: {sets: [n4], components: z, velocity: 0.01 cm/s}
    - prescribed_motion: {sets: [n2], components: x, velocity: 0.005 cm/s}
    - prescribed_motion: {sets: [n3], components: y, velocity: -0.002 cm/s}
