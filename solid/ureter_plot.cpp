// The probe plots: tools/plot_pressure.py under Debian's python (the one with matplotlib), found
// beside the sources. Plotting is a convenience: anything missing is a warning, never an error.
#include <cstdlib>
#include <fstream>
#include <string>

#include "common/log.hpp"
#include "solid/ureter_diagnostics.hpp"

namespace urosim::solid {
namespace {

namespace fs = std::filesystem;

// A single-quoted shell word.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The source tree's `relative`: $UROSIM_SOURCE_DIR, else up from the executable, reading the
// source dir out of the build dir's CMakeCache.txt on the way.
std::optional<fs::path> find_source_file(const fs::path& relative) {
  if (const char* env = std::getenv("UROSIM_SOURCE_DIR"))
    if (fs::exists(fs::path(env) / relative)) return fs::path(env) / relative;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  for (fs::path d = exe.parent_path(); !d.empty(); d = d.parent_path()) {
    if (fs::exists(d / relative)) return d / relative;
    std::ifstream cache(d / "CMakeCache.txt");
    const std::string key = "urosim_SOURCE_DIR:STATIC=";
    for (std::string line; std::getline(cache, line);)
      if (line.rfind(key, 0) == 0 && fs::exists(fs::path(line.substr(key.size())) / relative))
        return fs::path(line.substr(key.size())) / relative;
    if (d == d.root_path()) break;
  }
  return std::nullopt;
}

}  // namespace

std::vector<std::string> plot_probes(const std::filesystem::path& out) {
  const fs::path python = "/usr/bin/python3";
  const auto script = find_source_file("tools/plot_pressure.py");
  if (!fs::exists(python) || !script) {
    log_info("solid: warning: no plots (", fs::exists(python) ? "" : "/usr/bin/python3 missing; ",
             script ? "" : "tools/plot_pressure.py not found; set UROSIM_SOURCE_DIR", ")");
    return {};
  }
  const fs::path log = out / "plot.log";
  const std::string command = cat(quoted(python.string()), " ", quoted(script->string()), " ",
                                  quoted(out.string()), " > ", quoted(log.string()), " 2>&1");
  const int status = std::system(command.c_str());
  if (status != 0) {
    log_info("solid: warning: plotting failed (status ", status, "); see ", log.string());
    return {};
  }
  std::vector<std::string> pngs;
  for (const char* png : {"pressure_vs_time.png", "probe_ring_vs_time.png"})
    if (fs::exists(out / png)) pngs.emplace_back(png);
  std::error_code ec;
  fs::remove(log, ec);
  return pngs;
}

}  // namespace urosim::solid
