#pragma once
/// summary.yaml: what every run leaves in its out dir, also when it fails (ARCHITECTURE.md).
/// Sections keep the order in which they are first set.
#include <yaml-cpp/yaml.h>

#include <concepts>
#include <filesystem>
#include <string>
#include <vector>

namespace urosim {

class Summary {
 public:
  explicit Summary(std::string scene);

  void set_ok();                            ///< status: ok, error: null
  void set_failed(const std::string& why);  ///< status: failed, error: the one-line message
  bool failed() const;
  void set_wall_seconds(double s);

  /// A scalar in a top-level section: set("steps", "solid", 1000) -> steps: {solid: 1000}.
  void set(const std::string& section, const std::string& key, double value);
  void set(const std::string& section, const std::string& key, long value);
  void set(const std::string& section, const std::string& key, const std::string& value);
  void set(const std::string& section, const std::string& key, bool value);
  /// Without these, set(s, k, 5) would be ambiguous and set(s, k, "text") would pick the bool.
  void set(const std::string& section, const std::string& key, const char* value) {
    set(section, key, std::string(value));
  }
  template <std::integral T>
  requires(!std::same_as<T, bool>) void set(const std::string& section, const std::string& key,
                                            T value) {
    set(section, key, static_cast<long>(value));
  }
  /// A result scalar (results: {...}); CGS unless the name says otherwise.
  void result(const std::string& key, double value) { set("results", key, value); }
  /// A list of strings under a section (files: {plots: [a.png, b.png]}).
  void set_list(const std::string& section, const std::string& key,
                const std::vector<std::string>& values);

  /// Writes atomically (a temporary file, then rename): a reader never sees half a summary.
  void write(const std::filesystem::path& file) const;

  const YAML::Node& yaml() const { return doc_; }

 private:
  YAML::Node doc_;
};

/// Merges summary.fluid.yaml and summary.solid.yaml into one: status failed if either failed,
/// maps merged key by key, wall_seconds the larger. Writes `out` atomically.
void merge_summaries(const std::filesystem::path& a, const std::filesystem::path& b,
                     const std::filesystem::path& out);

/// Peak resident memory of this process in MB (VmHWM).
double peak_memory_mb();

}  // namespace urosim
