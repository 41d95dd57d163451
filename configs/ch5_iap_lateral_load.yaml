# Thesis 5.4-5.5.1 (Fig 5.3): what the intra-abdominal pressure does, on its own. A straight 4 cm
# segment of the ureter wall (Mesh 5's section, free ends) under a lateral load, gravity across
# the ureter (-y), with the IAP's spring law (Eqs 5.38-5.40: 4000 Ba x 0.025 cm^2 = 100 dyn per
# cm of drift per node, Eq 5.41). Without IAP nothing holds the segment and it falls freely
# (drift g t^2 / 2 = 4.9 cm by 0.1 s); with it the drift stays near m g / K per node (0.03 cm).
# tests/integration/ch5_iap_test.cpp runs it with, without and with the constant law.
scene: ch5_iap_lateral_load
time: {end: 0.1 s, solid_dt: auto}
output: {dir: out/ch5_iap_lateral_load, series_every: 1 ms}
solid:
  threads: 2
  mesh:
    generate: ureter
    resolution: mesh5
    element_size: 0.7 cm
    centerline: straight
    length: 4 cm
    cross_section: {shape: star, points: 5, lumen_area: 2 mm2, depth: 0.4, outer_radius: 0.25 cm,
                    sampling: lumen_arc_length}
  material: {model: linear, young: 5 kPa, poisson: 0.35, density: 1 g/cm3, damping: 1 P}
  effects:
    - gravity: {acceleration: [0, -981 cm/s2, 0]}
    - intra_abdominal_pressure: {law: spring, pressure: 4000 Ba}
