# Thesis 3.3.2, Figs 3.7-3.8: one tetrahedron of the nonlinear wall stretched along z by moving
# its apex node n4, the base free to contract laterally (n2 slides along x, n3 along y). The
# series (series.csv) traces equivalent strain (Eq 3.24) against the shear modulus used: our Fig 3.8.
scene: single_element_uniaxial
time: {end: 4 s, solid_dt: auto}
output: {dir: out/single_element_uniaxial, fields_every: 0.5 s, series_every: 0.05 s}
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
