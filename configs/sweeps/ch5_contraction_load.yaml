# Calibration of the contraction's traction (issue 3, "Loads are pressures"): the thesis chose its
# 1200 dyn per node to match Kiil's urometrogram; urosim calibrates its traction the same way, once,
# on the quick time-window scene: the smoothed peak contact pressure at the probe against the
# healthy 20-40 mmHg (../shared/reference/clinical.csv). The first case is the thesis's 1200 dyn
# per node converted with Eq 5.41's 0.025 cm^2 (4.8 kPa).
# Run: ./run sweep configs/sweeps/ch5_contraction_load.yaml
sweep: ch5_contraction_load
base: ../ch5_time_window_quick.yaml
cases:
  - {solid.effects.2.contraction.pressure: 4.8 kPa}
  - {solid.effects.2.contraction.pressure: 6.4 kPa}
  - {solid.effects.2.contraction.pressure: 9.6 kPa}
  - {solid.effects.2.contraction.pressure: 12.8 kPa}
results: [mid_peak_contact_pressure_mmHg, mid_pulse_duration_s, mid_pulse_half_width_s,
          min_lumen_area_fraction, max_closed_rings, min_gap_over_wall_thickness,
          max_diameter_reduction_percent, max_centre_drift_cm, energy_imbalance_relative]
