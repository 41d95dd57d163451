# The thesis's external loads of Table 3.4 (2500-15000 Ba, 20-120 dyn per node) on the clamped
# nonlinear tube, with the follower pressure and the thesis's per-node radial forces. Above the
# buckling pressure and, for the largest loads, beyond the calibrated law's smooth range (130 dyn
# per node, configs/materials/README.md): printed beside Table 3.4, not asserted.
sweep: tube_pressures_nonlinear
base: ../thick_tube_nonlinear.yaml
product:
  solid.effects.2.external_pressure.variant: [follower, radial_nodal_forces]
  solid.effects.2.external_pressure.pressure: [2500 Ba, 6250 Ba, 11250 Ba, 15000 Ba]
set: {solid.effects.2.external_pressure.area_per_node: 0.008 cm2}
results: [outer_radial_displacement_mid, outer_radial_displacement_mid_min,
          outer_radial_displacement_mid_max, max_von_mises, max_equivalent_strain]
