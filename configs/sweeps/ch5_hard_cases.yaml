# Issue 3, acceptance 4: the hard cases of the quick time-window scene, at the scene's own damping
# (never raised for a case). Loads are the thesis's per-node forces converted with Eq 5.41's
# 0.025 cm^2 per surface node (p = f / 0.025 cm^2): 200 and 450 dyn (the drug case of 6.3, whose
# 450 dyn "prevents a complete closure", L.1862), the nominal 1200 dyn (5.5.2) and 5000 dyn (four
# times nominal); then the faster wave (6 cm/s) at the scene's calibrated traction (9.6 kPa).
# Two cases at once on one thread each (2 cores: better than one case on two threads).
# min_lumen_area_fraction must fall monotonically with the load (tests/integration/ch5_hard_cases_test).
# The fine-mesh case (a 2 cm segment at mesh1 for 0.1 s) is configs/ch5_mesh1_segment.yaml.
# Run: ./run sweep configs/sweeps/ch5_hard_cases.yaml
sweep: ch5_hard_cases
base: ../ch5_time_window_quick.yaml
set: {solid.threads: 1}
parallel: 2
cases:
  - {solid.effects.2.contraction.pressure: 0.8 kPa}    # 200 dyn per node
  - {solid.effects.2.contraction.pressure: 1.8 kPa}    # 450 dyn
  - {solid.effects.2.contraction.pressure: 4.8 kPa}    # 1200 dyn (the thesis's nominal)
  - {solid.effects.2.contraction.pressure: 20 kPa}     # 5000 dyn
  - {solid.effects.2.contraction.speed: 6 cm/s}
results: [mid_peak_contact_pressure_mmHg, mid_pulse_duration_s, min_lumen_area_fraction,
          max_closed_rings, min_gap_over_wall_thickness, max_diameter_reduction_percent,
          max_centre_drift_cm, energy_imbalance_relative]
