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
  FluidRun r;
  r.out = binary_dir() / "test_out" / name;
  std::filesystem::remove_all(r.out);
  std::filesystem::create_directories(r.out);
  std::string cmd =
      shell_quote(UROSIM_MPIEXEC) + " -q --oversubscribe --allow-run-as-root -np " +
      std::to_string(ranks) + " " + shell_quote((binary_dir() / "fluid" / "fluid").string()) + " " +
      shell_quote((source_dir() / scene).string()) + " --out " + shell_quote(r.out.string());
  for (const auto& s : sets)
    cmd += " --set " + shell_quote(s);
  cmd += " 2> " + shell_quote((r.out / "log.txt").string());
  const int raw = std::system(cmd.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream log(r.out / "log.txt");
  r.log.assign(std::istreambuf_iterator<char>(log), {});
  if (std::filesystem::exists(r.out / "summary.yaml"))
    r.summary = YAML::LoadFile((r.out / "summary.yaml").string());
  if (std::filesystem::exists(r.out / "scene.yaml"))
    r.scene = YAML::LoadFile((r.out / "scene.yaml").string());
  return r;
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
