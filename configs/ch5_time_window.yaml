# Thesis 5.3.2 and 5.5.2: peristalsis as a time window per cross-section (Eq 5.15, errata.md: each
# section's window is `window` long, ramps up and down over the time the contraction takes from one
# ring to the next, and successive sections start ring spacing / speed apart), travelling at
# 3.5 cm/s (Table 5.1) along the whole default ureter at Mesh 4 (Table 4.1), held in place by the
# intra-abdominal pressure, the lumen closing onto itself through contact. The contact pressure at
# the probe in the middle is the thesis's Fig 5.6 "Computational 2" (2.3 s pulse, ~20 mmHg).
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
# The wall's inertia plays no part (the load changes over 0.2 s, the wall rings at ~1 kHz): masses
# are scaled (`mass_scaling`, README) so that every element's limit at E = 1 MPa, the modulus the
# closing folds reach, is 20 us. On the quick time-window scene that adds 341% of the mass, takes
# 6.4x fewer steps and changes neither the peak (30.96 mmHg) nor the pulse (2.39 s) nor the lumen
# (0.139) in their printed digits; the contact penalty does not depend on it.
scene: ch5_time_window
time: {end: 6.5 s, solid_dt: auto}
output:
  dir: out/ch5_time_window
  series_every: 2 ms
  fields_every: 0.5 s
  snapshots: [0.5 s, 1 s, 1.5 s, 2.5 s]            # Fig 5.8
  probes: [{name: mid, arc_length: 11.3 cm}]        # "around the middle of the ureter" (L.1801)
  smoothing: {window: 0.25 s, order: 3}             # Savitzky-Golay, as 5.5.2 filtered
solid:
  threads: 2
  mesh:
    generate: ureter
    resolution: mesh4
    layers: 3          # two elements through the wall: one locks in bending and the lumen stays open
    element_size: 0.7 cm
    centerline: geometry/centerline_default.csv
    cross_section: {shape: star, points: 5, lumen_area: 2 mm2, depth: 0.4, outer_radius: 0.25 cm,
                    sampling: lumen_arc_length}   # even lumen spacing: IB points and contact
  material: {model: equivalent_strain_table, table: materials/ureter_fung.csv, poisson: 0.35,
             density: 1 g/cm3, damping: 5 P, bulk_strain: volumetric}
  effects:
    - fixed_nodes: {sets: [end_proximal, end_distal], components: xyz}
    - intra_abdominal_pressure: {law: constant, pressure: 4000 Ba}   # ~100 dyn per node (5.5.2)
    - contraction: {name: A, model: time_window, pressure: 9.6 kPa, window: 2.3 s,
                    speed: 3.5 cm/s, start: 0 cm}
    - contact: {modulus: 100 kPa, damping: 0.2}
  solve: {mode: dynamic, mass_scaling: {dt: 20 us, modulus: 1 MPa}}
