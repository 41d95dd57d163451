#pragma once
/// The command line both executables share: `NAME SCENE.yaml [--out DIR] [--set key=value]...`.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace urosim {

class Scene;

struct CommandLine {
  std::filesystem::path scene;
  std::optional<std::filesystem::path> out;
  std::vector<std::string> overrides;
};

/// @param program  "solid" or "fluid", for the messages
/// @throws InputError for an unknown argument or a missing scene.
CommandLine parse_command_line(const std::string& program, int argc, char** argv);

/// The out dir: --out, else the scene's output.dir, else out/<scene file stem>.
std::filesystem::path out_dir(const CommandLine& args, const Scene* scene);

}  // namespace urosim
