# The thesis's external loads of Tables 3.1 and 3.3 (2500-11250 Ba) on the clamped linear tube,
# with the follower pressure and with the thesis's per-node radial forces (0.008 cm^2 per node).
# These loads exceed the ring's buckling pressure (~900-1400 Ba, errata.md): the results are
# printed, not asserted (the long test LongTubeReport prints them beside the 1D solution and Lame).
sweep: tube_pressures
base: ../thick_tube_linear.yaml
product:
  solid.effects.2.external_pressure.variant: [follower, radial_nodal_forces]
  solid.effects.2.external_pressure.pressure: [2500 Ba, 3750 Ba, 6250 Ba, 8750 Ba, 11250 Ba]
set: {solid.effects.2.external_pressure.area_per_node: 0.008 cm2}
results: [outer_radial_displacement_mid, outer_radial_displacement_mid_min,
          outer_radial_displacement_mid_max, max_von_mises, max_equivalent_strain]
