// merge_summaries DIR [STATUS]: what `run` calls after a coupled job whose fluid leader did not
// merge the two sides' summaries (a side died): DIR/summary.yaml from summary.fluid.yaml and
// summary.solid.yaml as they exist (a missing one is a side that died), status failed with the
// reason; STATUS, the job's exit status, fails a merge whose sides both said ok.
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/summary.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: merge_summaries DIR [STATUS]\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  const int status = argc > 2 ? std::stoi(argv[2]) : 0;
  try {
    urosim::merge_summaries(dir / "summary.fluid.yaml", dir / "summary.solid.yaml",
                            dir / "summary.yaml");
    YAML::Node merged = YAML::LoadFile((dir / "summary.yaml").string());
    if (status != 0 && merged["status"].as<std::string>() == "ok") {
      merged["status"] = "failed";
      merged["error"] = "the coupled job exited with status " + std::to_string(status) +
                        " after both sides reported ok";
      const auto tmp = dir / "summary.yaml.tmp";
      std::ofstream(tmp) << merged << "\n";
      std::filesystem::rename(tmp, dir / "summary.yaml");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "merge_summaries: %s\n", e.what());
    return 1;
  }
  return 0;
}
