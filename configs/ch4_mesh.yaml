# Thesis 4.2.3 (Table 4.1, Fig 4.7): the mesh study of the ureter wall. The whole default ureter at
# one of the resolutions mesh1 (finest) .. mesh5 (coarsest), struck by the thesis's radial load of
# 500 dyn per node on the outer wall, here as the pressure it converts to (Eq 5.41's 0.025 cm^2
# per surface node: 20,000 Ba = 2 kPa), ramped over 1 ms. The von Mises stress at one observation node (outer
# wall, mid-ureter) is compared at the same simulated time, 1 ms, on every mesh: the thesis
# compared "after 10 time steps" of different lengths (errata.md), which is not one instant.
# ch4_mesh_study.yaml runs the five meshes (tests/integration/ch4_mesh_test.cpp checks three).
scene: ch4_mesh
time: {end: 1 ms, solid_dt: auto}
output:
  dir: out/ch4_mesh
  series_every: 0.05 ms
  observe_node: [0.25 cm, 0, 11.25 cm]   # the node nearest to this point: outer wall, mid-ureter
solid:
  threads: 2
  mesh:
    generate: ureter
    resolution: mesh4
    element_size: 0.7 cm
    centerline: geometry/centerline_default.csv
    cross_section: {shape: star, points: 5, lumen_area: 2 mm2, depth: 0.4, outer_radius: 0.25 cm,
                    sampling: lumen_arc_length}   # even lumen spacing: IB points and contact
  material: {model: linear, young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 1 P}
  effects:
    - external_pressure: {sets: [outer], pressure: 2 kPa, ramp: 1 ms}
