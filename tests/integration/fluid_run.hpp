#pragma once
// Runs the fluid executable under mpirun on a shipped scene with --set overrides, as a user
// would, and reads what it leaves (summary.yaml, checkpoint.h5).
#include <hdf5.h>

#include <string>
#include <vector>

#include "solid_run.hpp"

namespace urosim::testing {

using FluidRun = SolidRun;

/// `mpirun -np ranks fluid <scene> --out <binary>/test_out/<name> --set ...`.
inline FluidRun run_fluid(const std::string& scene, const std::vector<std::string>& sets,
                          const std::string& name, int ranks = 1) {
  return run_executable(shell_quote(UROSIM_MPIEXEC) +
                            " -q --oversubscribe --allow-run-as-root -np " + std::to_string(ranks) +
                            " " + shell_quote((binary_dir() / "fluid" / "fluid").string()),
                        scene, sets, name);
}

/// A dataset of doubles (any shape, flattened) from an HDF5 file, read serially.
inline std::vector<double> read_h5(const std::filesystem::path& file, const std::string& dataset) {
  std::vector<double> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return out;
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  if (d >= 0) {
    const hid_t space = H5Dget_space(d);
    out.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
    H5Sclose(space);
    H5Dclose(d);
  }
  H5Fclose(f);
  return out;
}

/// max |a - b| / max |b| (1 when the sizes differ or b is empty).
inline double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || b.empty()) return 1.0;
  double diff = 0, scale = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff = std::max(diff, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return scale > 0 ? diff / scale : diff;
}

}  // namespace urosim::testing
