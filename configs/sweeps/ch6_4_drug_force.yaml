# Thesis 6.5 (Fig 6.8): the drug case's contraction force, the table's 200 dyn against the
# text's 450 (errata.md), on configs/ch6_4_drug.yaml: the velocity profile through the weak
# contraction at 0.3 and 1 s and the reflux behind each contraction.
# Run: ./run sweep configs/sweeps/ch6_4_drug_force.yaml   (each case is a whole coupled scene)
sweep: ch6_4_drug_force
base: ../ch6_4_drug.yaml
cases:
  - {solid.effects.2.contraction.force_per_node: 200 dyn, solid.effects.3.contraction.force_per_node: 200 dyn}
  - {solid.effects.2.contraction.force_per_node: 450 dyn, solid.effects.3.contraction.force_per_node: 450 dyn}
results: [max_wall_shear_stress, reflux_volume_A, reflux_volume_B, max_pressure_gradient,
          mean_bolus_velocity]
