#include "common/cli.hpp"

#include "common/error.hpp"
#include "common/scene.hpp"

namespace urosim {

CommandLine parse_command_line(const std::string& program, int argc, char** argv) {
  CommandLine a;
  const std::string usage =
      cat("usage: ", program, " SCENE.yaml [--out DIR] [--set key.path=value]...");
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "--out" || arg == "--set") && i + 1 < argc) {
      if (arg == "--out")
        a.out = argv[++i];
      else
        a.overrides.emplace_back(argv[++i]);
    } else if (arg.rfind("--set=", 0) == 0) {
      a.overrides.push_back(arg.substr(6));
    } else if (arg.rfind("--", 0) != 0 && a.scene.empty()) {
      a.scene = arg;
    } else {
      throw InputError(cat(program, ": unknown argument '", arg, "'; ", usage));
    }
  }
  UROSIM_CHECK(!a.scene.empty(), program, ": no scene given; ", usage);
  return a;
}

std::filesystem::path out_dir(const CommandLine& args, const Scene* scene) {
  if (args.out) return *args.out;
  if (scene && scene->root().raw()["output"] && scene->root().raw()["output"]["dir"])
    return scene->root().raw()["output"]["dir"].as<std::string>();
  return std::filesystem::path("out") / args.scene.stem();
}

}  // namespace urosim
