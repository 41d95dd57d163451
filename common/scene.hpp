#pragma once
/// The scene: a YAML file, checked key by key. Each component reads its own keys through a Node and
/// then calls Node::done(), which rejects every key it did not ask for (with a did-you-mean). The
/// set of keys a component asks for *is* the schema (STYLE rules 3 and 8).
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/units.hpp"

namespace urosim {

/// A checked view of one YAML map (or a scalar inside a list). Copies share the "asked" key set.
class Node {
 public:
  Node(YAML::Node node, std::string path);

  /// The full key path ("solid.material"); "" for the root.
  const std::string& path() const { return path_; }
  /// The full path of a child key ("solid.material.young").
  std::string path_of(const std::string& key) const;
  /// True when `key` is present. Marks `key` as known either way.
  bool has(const std::string& key) const;

  /// A required map child. @throws InputError naming the path when missing or not a map.
  Node child(const std::string& key) const;
  /// A map child if present.
  std::optional<Node> optional_child(const std::string& key) const;

  /// A required quantity in CGS ("2500 Ba" for Dim::pressure). @throws InputError on a missing key,
  /// a non-scalar, or a bad unit (the message names the key and the accepted units).
  double quantity(const std::string& key, Dim dim) const;
  /// An optional quantity with its default (in CGS).
  double quantity(const std::string& key, Dim dim, double fallback) const;
  /// A fixed-length list of quantities ("[0, 0, -981 cm/s2]"); n = 0 accepts any length.
  std::vector<double> quantities(const std::string& key, Dim dim, std::size_t n = 0) const;

  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  /// One of `options`; an unknown value lists the accepted ones (with a did-you-mean).
  std::string choice(const std::string& key, const std::vector<std::string>& options) const;
  std::string choice(const std::string& key, const std::vector<std::string>& options,
                     const std::string& fallback) const;
  std::vector<std::string> texts(const std::string& key) const;  ///< a list of strings (or one)
  long integer(const std::string& key) const;
  long integer(const std::string& key, long fallback) const;
  bool flag(const std::string& key, bool fallback) const;  ///< true/false, yes/no, on/off

  /// A value that is either the word `word` (returns nullopt) or a quantity: "solid_dt: auto".
  std::optional<double> quantity_or_word(const std::string& key, Dim dim, const std::string& word,
                                         std::optional<double> fallback) const;

  /// A list of maps, each a Node with path "key.i". Missing key: empty list.
  std::vector<Node> list(const std::string& key) const;

  /// For a list item written as `- name: {...}`: the single key and its map (path "....i.name").
  /// @throws InputError when the item is not a map with exactly one key.
  std::pair<std::string, Node> single_entry() const;

  /// Every present key must have been asked for; else InputError "solid.materail: unknown key;
  /// did you mean 'material'? accepted: mesh, material, effects".
  void done() const;

  /// The underlying YAML (for hashing and echoing).
  const YAML::Node& raw() const { return node_; }

 private:
  YAML::Node scalar_at(const std::string& key) const;  // required scalar
  YAML::Node node_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> asked_;
};

/// A loaded scene file with --set overrides applied.
class Scene {
 public:
  /// Reads `file`, applies each override "a.b.0.c=value" (the value parsed as YAML; list items by
  /// index; an index out of range or a path through a scalar is an InputError naming it).
  /// @throws InputError for a missing file or a YAML syntax error (file and line in the message).
  static Scene load(const std::filesystem::path& file, const std::vector<std::string>& overrides);

  Node root() const { return Node(doc_, ""); }
  const std::filesystem::path& file() const { return file_; }
  /// `scene:` name, or the file stem when absent.
  const std::string& name() const { return name_; }
  /// A hash (hex, 16 digits) of the scene after overrides: both executables of a coupled run
  /// compare it.
  const std::string& hash() const { return hash_; }
  /// The scene after overrides, as YAML text (written into the out dir as scene.yaml).
  std::string dump() const;

 private:
  YAML::Node doc_;
  std::filesystem::path file_;
  std::string name_, hash_;
};

/// Levenshtein-nearest candidate within distance <= max(2, |word|/3), or "" when none is close.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace urosim
