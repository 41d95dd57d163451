#pragma once
/// The wall material of Eq 2.45 with a constant or a tabulated secant shear modulus (thesis 3.3.2).
#include <filesystem>
#include <optional>
#include <vector>

namespace urosim::solid {

/// Secant shear modulus against equivalent strain (Eq 3.24), read from CSV: '#' comment lines, an
/// optional header line, then "equivalent_strain, shear_modulus_Ba" rows, strains strictly
/// increasing from >= 0. Linear interpolation; outside the table the end value is used (clamped).
class ShearModulusTable {
 public:
  ShearModulusTable(std::vector<double> strains, std::vector<double> moduli);
  /// @throws InputError naming the file and line: missing file, non-numeric cell, strains not
  /// strictly increasing, a modulus <= 0, fewer than 2 rows.
  static ShearModulusTable from_csv(const std::filesystem::path& file);

  /// G(eps) with linear interpolation; sets `clamped` when eps lies outside the table.
  double operator()(double eps, bool& clamped) const;
  double max_modulus() const;
  /// The largest G the table gives for equivalent strains in [0, eps].
  double max_modulus_up_to(double eps) const;
  double min_modulus() const;
  const std::vector<double>& strains() const { return eps_; }
  const std::vector<double>& moduli() const { return g_; }

 private:
  std::vector<double> eps_, g_;
  std::vector<double> running_max_;  // max of g_[0..k]: max_modulus_up_to in O(log n)
  // 1 / the row spacing when the strains are evenly spaced (a generated table): the row is
  // computed, not searched (every element looks G up each step). 0 otherwise.
  double inv_spacing_ = 0;
  /// The upper_bound row of eps: the first with eps_[i] > eps (eps_.front() <= eps < eps_.back()).
  std::size_t row_above(double eps) const;
};

/// Material constants. E = 2 G (1 + nu) with nu fixed; a table, when present, replaces G.
struct WallMaterial {
  double shear_modulus = 0;  ///< G (Ba) of the linear law; ignored when `table` is set
  double poisson = 0.35;     ///< nu
  double density = 1.0;      ///< g/cm^3
  double damping = 0.0;      ///< mu_bar of Eq 2.45 (P = g/(cm s))
  std::optional<ShearModulusTable> table;
  /// The strain a table wall's bulk modulus K = 2 G (1 + nu) / (3 (1 - 2 nu)) follows. Eq 2.45 as
  /// printed (false) takes G of the equivalent (shear) strain, Eq 3.24: then no strain energy
  /// exists, and a closed strain cycle of 20% returns up to a quarter of its peak work as a surplus
  /// that a vibrating closed lumen feeds on (tests/unit/solid/test_wall_energy.cpp). With K
  /// following the volume change (true, `bulk_strain: volumetric`), the volumetric term is a
  /// function of J alone and the surplus falls below 0.5% at 20% strain.
  bool volumetric_bulk = false;
  /// The table as a strain-energy potential (equivalent_strain_potential.hpp) instead of Eq 2.45
  /// with a looked-up G (which is not hyperelastic).
  bool potential = false;

  /// Largest shear modulus the law can use (the table's maximum): the stable time step uses it.
  double max_shear_modulus() const { return table ? table->max_modulus() : shear_modulus; }
};

}  // namespace urosim::solid
