# The quick variant of ch5_constant_force.yaml, for a quick look and the tests: a 6 cm segment of the default
# ureter around its middle (arc length 8.3-14.3 cm), one pulse passing the probe at its centre,
# Mesh 5's 20 points around on 3 layers through the wall. Otherwise that scene, whose
# description follows.
#
# Thesis 5.3.1 and 5.5.2: peristalsis as a constant radial load in a window of 4 cm (5.5.2; Table
# 5.1 says 3 cm) moving at 3.5 cm/s (Eqs 5.1-5.11, centre from the initial coordinates), along the
# whole default ureter at Mesh 4 (Table 4.1), held in place by the intra-abdominal pressure, the
# lumen closing onto itself through contact. The contact pressure at the probe in the middle is
# the thesis's Fig 5.6 "Computational 1" (1.25 s pulse, ~20 mmHg).
#
# The traction, 9.6 kPa (2400 dyn per node with Eq 5.41's 0.025 cm^2), is calibrated once on the
# quick time-window scene to the clinical 20-40 mmHg peak (configs/sweeps/ch5_contraction_load.yaml,
# README): 6.4 kPa gives 15 mmHg there and 12.8 kPa 48 mmHg; the thesis's 1200 dyn converted
# (4.8 kPa) 5.5 mmHg.
#
# Wall: the thesis does not say which wall chapter 5 used. Its linear 5 kPa wall cannot carry a
# contraction of clinical strength: its bulk modulus is 55.6 kPa, so 3 kPa on a closed section
# compresses it by half, and elements invert (measured on the quick variant at 1.97 s). This is
# the nonlinear wall of chapter 3 (configs/materials/ureter_fung.csv), which stiffens; contact's
# `modulus` is the Young's modulus the closing wall reaches (100 kPa at eps ~ 0.3), which sets the
# penalty (its deepest overlap: 2.4% of the wall; 30 kPa let it reach 8.6%), and contact damping
# (0.2 of critical) damps the penalty spring struck by the closing wall. The damping of 5 P keeps the closing wall from chattering
# (1 P inverts an element at 0.45 s on the quick variant).
# Its bulk modulus follows the volume change (`bulk_strain: volumetric`): Eq 2.45 as printed takes
# it from the shear strain, and such a wall stores no energy: once closed, the lumen pumped its
# kinetic energy from 1 to 4000 erg and shook (README; tests/unit/solid/test_wall_energy.cpp).
# The ends are held (the PUJ and UVJ are attached to the pelvis and the bladder): a free end of
# this soft wall folds sideways under the contraction.
# No mass scaling (ch5_time_window.yaml has it): this load switches on at once at each node, so the
# wall's inertia and its damping ratio matter; scaled as the time window's (+341% mass) an element
# inverts at 0.19 s on the quick variant.
scene: ch5_constant_force_quick
time: {end: 3.5 s, solid_dt: auto}
output:
  dir: out/ch5_constant_force_quick
  series_every: 2 ms
  fields_every: 0.5 s
  probes: [{name: mid, arc_length: 11.3 cm}]        # the segment's centre
  smoothing: {window: 0.25 s, order: 3}             # Savitzky-Golay, as 5.5.2 filtered
solid:
  threads: 2
  mesh:
    generate: ureter
    resolution: mesh5
    layers: 3          # two elements through the wall: one locks in bending and the lumen stays open
    segment: [8.3 cm, 14.3 cm]
    element_size: 0.7 cm
    centerline: geometry/centerline_default.csv
    cross_section: {shape: star, points: 5, lumen_area: 2 mm2, depth: 0.4, outer_radius: 0.25 cm,
                    sampling: lumen_arc_length}   # even lumen spacing: IB points and contact
  material: {model: equivalent_strain_table, table: materials/ureter_fung.csv, poisson: 0.35,
             density: 1 g/cm3, damping: 5 P, bulk_strain: volumetric}
  effects:
    - fixed_nodes: {sets: [end_proximal, end_distal], components: xyz}
    - intra_abdominal_pressure: {law: constant, pressure: 4000 Ba}   # ~100 dyn per node (5.5.2)
    - contraction: {name: A, model: constant_window, pressure: 9.6 kPa, length: 4 cm,
                    speed: 3.5 cm/s, start: 8.3 cm}
    - contact: {modulus: 100 kPa, damping: 0.2}
