# Thesis 4.2.3: the mesh study (Table 4.1, Fig 4.7) over mesh5 .. mesh1 of ch4_mesh.yaml: von Mises
# stress at the observation node at 1 ms, and the cost per step (sweep.csv's wall seconds and
# each case's summary cost.ns_per_element_step; Table 4.1: 0.3-30 s per step on clusters).
# Run: ./run sweep configs/ch4_mesh_study.yaml
sweep: ch4_mesh_study
base: ch4_mesh.yaml
cases:
  - {solid.mesh.resolution: mesh5}
  - {solid.mesh.resolution: mesh4}
  - {solid.mesh.resolution: mesh3}
  - {solid.mesh.resolution: mesh2}
  - {solid.mesh.resolution: mesh1}
results: [observe_node_von_mises_end, observe_node_von_mises_peak]
