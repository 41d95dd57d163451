#pragma once
// Runs the solid executable on a shipped scene with --set overrides, as a user would, and reads
// what it leaves: summary.yaml and the scene after overrides (scene.yaml).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/units.hpp"

namespace urosim::testing {

struct SolidRun {
  int status = -1;
  std::filesystem::path out;
  YAML::Node summary;
  YAML::Node scene;  // after overrides
  std::string log;

  double result(const std::string& key) const { return summary["results"][key].as<double>(); }
  /// A quantity of the scene after overrides, in CGS ("solid.mesh.inner_radius").
  double quantity(const std::string& path, Dim dim) const {
    YAML::Node n = YAML::Clone(scene);
    std::stringstream ss(path);
    std::string part;
    while (std::getline(ss, part, '.')) {
      if (n.IsSequence())
        n = n[std::stoi(part)];
      else
        n = n[part];
    }
    return parse_quantity(n.as<std::string>(), dim, path);
  }
};

inline std::filesystem::path source_dir() {
  return UROSIM_SOURCE_DIR;
}
inline std::filesystem::path binary_dir() {
  return UROSIM_BINARY_DIR;
}

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s)
    q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs `<launcher> <scene> --out <binary>/test_out/<name> --set ...` (scene relative to the
/// source tree; the launcher already quoted) and reads what the run leaves.
inline SolidRun run_executable(const std::string& launcher, const std::string& scene,
                               const std::vector<std::string>& sets, const std::string& name) {
  SolidRun r;
  r.out = binary_dir() / "test_out" / name;
  std::filesystem::remove_all(r.out);
  std::filesystem::create_directories(r.out);
  std::string cmd = launcher + " " + shell_quote((source_dir() / scene).string()) + " --out " +
                    shell_quote(r.out.string());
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

/// Runs `solid <scene> --out <binary>/test_out/<name> --set ...`.
inline SolidRun run_solid(const std::string& scene, const std::vector<std::string>& sets,
                          const std::string& name) {
  return run_executable(shell_quote((binary_dir() / "solid" / "solid").string()), scene, sets,
                        name);
}

/// The shipped scene as written (no run): for parameters a test needs before or without a run.
inline SolidRun scene_only(const std::string& scene) {
  SolidRun r;
  r.scene = YAML::LoadFile((source_dir() / scene).string());
  return r;
}

}  // namespace urosim::testing
