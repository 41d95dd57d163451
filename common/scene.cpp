// The checked scene reader. The asked set holds full key paths and is shared by every Node cut from
// one root, so a key asked through any view of a map counts for that map's done().
#include "common/scene.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <numeric>
#include <sstream>
#include <system_error>

#include "common/error.hpp"

namespace urosim {
namespace {

// How a value reads in a "got ..." clause.
std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return cat("'", n.Scalar(), "'");
  if (n.IsSequence()) return "a list";
  return "a map";
}

std::string key_text(const YAML::Node& key) {
  return key.IsScalar() ? key.Scalar() : YAML::Dump(key);
}

std::string join(const std::vector<std::string>& items, const std::string& sep = ", ") {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += sep;
    out += item;
  }
  return out;
}

std::string with_article(Dim dim) {
  const std::string_view name = dim_name(dim);
  return cat(name.find_first_of("aeiou") == 0 ? "an " : "a ", name);
}

std::string expected_quantity(Dim dim) {
  if (dim == Dim::none) return "a number";
  return cat(with_article(dim), " (", accepted_units(dim), ")");
}

// "solid.material: missing; expected a map of settings; did you mean 'materail'?" — a typo of a
// required key is reported where the key is missed, before done() could see the typo.
std::string missing(const Node& n, const std::string& key, const std::string& expected) {
  std::vector<std::string> present;
  if (n.raw().IsMap())
    for (const auto& kv : n.raw())
      present.push_back(kv.first.as<std::string>());
  const std::string near = did_you_mean(key, present);
  return cat(n.path_of(key), ": missing; expected ", expected,
             near.empty() ? "" : cat("; did you mean '", near, "'?"));
}

// A required scalar child; `expected` completes "expected ..." in the message.
YAML::Node required_scalar(const Node& n, const std::string& key, const std::string& expected) {
  UROSIM_CHECK(n.has(key), missing(n, key, expected));
  YAML::Node v = n.raw()[key];
  UROSIM_CHECK(v.IsScalar(), n.path_of(key), ": expected ", expected, ", got ", describe(v));
  return v;
}

// The node itself, or an empty map when null: "contact:" and "contact: {}" mean the same.
YAML::Node map_or_empty(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return YAML::Node(YAML::NodeType::Map);
  return n;
}

std::optional<long> to_integer(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  long v = 0;
  const auto [stop, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || s.empty() || stop != s.data() + s.size()) return std::nullopt;
  return v;
}

std::size_t levenshtein(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// A deep copy with no shared sub-nodes: YAML::Clone keeps anchors/aliases shared, so an override
// through one alias would silently change the other places too.
YAML::Node deep_copy(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar: {
      YAML::Node out(n.Scalar());
      out.SetTag(n.Tag());
      return out;
    }
    case YAML::NodeType::Sequence: {
      YAML::Node out(YAML::NodeType::Sequence);
      for (const auto& item : n)
        out.push_back(deep_copy(item));
      return out;
    }
    case YAML::NodeType::Map: {
      YAML::Node out(YAML::NodeType::Map);
      for (const auto& kv : n)
        out[deep_copy(kv.first)] = deep_copy(kv.second);
      return out;
    }
    default:
      return YAML::Node(YAML::NodeType::Null);
  }
}

std::optional<std::size_t> to_index(const std::string& s) {
  if (s.empty() ||
      !std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); }))
    return std::nullopt;
  std::size_t v = 0;
  const auto [stop, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc()) return std::nullopt;
  return v;
}

// Applies one "a.b.0.c=value" to `doc`.
void apply_override(YAML::Node& doc, const std::string& text) {
  const auto eq = text.find('=');
  UROSIM_CHECK(eq != std::string::npos && eq > 0, "override '", text,
               "': expected key.path=value, e.g. 'time.end=2 s'");
  const std::string path = text.substr(0, eq);
  const std::string value_text = text.substr(eq + 1);

  std::vector<std::string> segments;
  std::stringstream split(path);
  for (std::string seg; std::getline(split, seg, '.');)
    segments.push_back(seg);
  UROSIM_CHECK(!path.ends_with('.') && std::none_of(segments.begin(), segments.end(),
                                                    [](auto& s) { return s.empty(); }),
               "override '", text, "': empty segment in key path '", path, "'");

  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw InputError(cat("override '", text, "': the value is not valid YAML: ", e.msg));
  }

  // reset() rebinds; operator= on a YAML::Node would overwrite the node it refers to.
  YAML::Node cur;
  cur.reset(doc);
  std::string where;  // the path walked so far, for messages
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string& seg = segments[i];
    const bool last = i + 1 == segments.size();
    const std::string here = where.empty() ? "the scene" : cat("'", where, "'");
    YAML::Node next;
    if (cur.IsSequence()) {
      const auto index = to_index(seg);
      UROSIM_CHECK(index, "override '", text, "': ", here, " is a list; use an index 0..",
                   cur.size() == 0 ? 0 : cur.size() - 1, " instead of '", seg, "'");
      UROSIM_CHECK(*index < cur.size(), "override '", text, "': index ", *index,
                   " is out of range for ", here, " (", cur.size(), " items)");
      if (last) {
        cur[*index] = value;
        return;
      }
      next.reset(cur[*index]);
    } else if (cur.IsMap() || cur.IsNull() || !cur.IsDefined()) {
      // A missing key is created: the owner's done() then reports it with a did-you-mean.
      if (last) {
        cur[seg] = value;
        return;
      }
      next.reset(cur[seg]);
    } else {
      throw InputError(cat("override '", text, "': ", here, " is a value (", describe(cur),
                           "), not a map or list; cannot set '", seg, "' inside it"));
    }
    cur.reset(next);
    where = where.empty() ? seg : cat(where, ".", seg);
  }
}

std::string fnv1a_hex(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

}  // namespace

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  std::string best;
  std::size_t best_distance = limit + 1;
  for (const auto& c : candidates) {
    const std::size_t d = levenshtein(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Node

Node::Node(YAML::Node node, std::string path)
    : node_(map_or_empty(node)),
      path_(std::move(path)),
      asked_(std::make_shared<std::set<std::string>>()) {}

std::string Node::path_of(const std::string& key) const {
  return path_.empty() ? key : cat(path_, ".", key);
}

bool Node::has(const std::string& key) const {
  asked_->insert(path_of(key));
  return node_.IsMap() && node_[key].IsDefined();
}

YAML::Node Node::scalar_at(const std::string& key) const {
  return required_scalar(*this, key, "a value");
}

Node Node::child(const std::string& key) const {
  UROSIM_CHECK(has(key), missing(*this, key, "a map of settings"));
  auto out = optional_child(key);
  return *out;
}

std::optional<Node> Node::optional_child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  const YAML::Node v = node_[key];
  UROSIM_CHECK(v.IsMap() || v.IsNull(), path_of(key), ": expected a map of settings, got ",
               describe(v));
  Node out(v, path_of(key));
  out.asked_ = asked_;
  return out;
}

double Node::quantity(const std::string& key, Dim dim) const {
  const YAML::Node v = required_scalar(*this, key, expected_quantity(dim));
  return parse_quantity(v.Scalar(), dim, path_of(key));
}

double Node::quantity(const std::string& key, Dim dim, double fallback) const {
  return has(key) ? quantity(key, dim) : fallback;
}

std::vector<double> Node::quantities(const std::string& key, Dim dim, std::size_t n) const {
  const std::string expected = n == 0
                                   ? cat("a list of ", expected_quantity(dim))
                                   : cat("a list of ", n, " values, each ", expected_quantity(dim));
  UROSIM_CHECK(has(key), missing(*this, key, expected));
  const YAML::Node v = node_[key];
  UROSIM_CHECK(v.IsSequence(), path_of(key), ": expected ", expected, ", got ", describe(v));
  UROSIM_CHECK(n == 0 || v.size() == n, path_of(key), ": expected ", n, " values, got ", v.size());
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string item_path = cat(path_of(key), ".", i);
    UROSIM_CHECK(v[i].IsScalar(), item_path, ": expected ", expected_quantity(dim), ", got ",
                 describe(v[i]));
    out.push_back(parse_quantity(v[i].Scalar(), dim, item_path));
  }
  return out;
}

std::string Node::text(const std::string& key) const {
  return scalar_at(key).Scalar();
}

std::string Node::text(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

std::string Node::choice(const std::string& key, const std::vector<std::string>& options) const {
  const std::string accepted = join(options);
  const std::string value = required_scalar(*this, key, cat("one of ", accepted)).Scalar();
  if (std::find(options.begin(), options.end(), value) != options.end()) return value;
  const std::string near = did_you_mean(value, options);
  throw InputError(cat(path_of(key), ": unknown value '", value, "'",
                       near.empty() ? "" : cat("; did you mean '", near, "'?"),
                       near.empty() ? "; " : " ", "accepted: ", accepted));
}

std::string Node::choice(const std::string& key, const std::vector<std::string>& options,
                         const std::string& fallback) const {
  return has(key) ? choice(key, options) : fallback;
}

std::vector<std::string> Node::texts(const std::string& key) const {
  UROSIM_CHECK(has(key), missing(*this, key, "a list of names"));
  const YAML::Node v = node_[key];
  if (v.IsScalar()) return {v.Scalar()};
  UROSIM_CHECK(v.IsSequence(), path_of(key), ": expected a list of names, got ", describe(v));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    UROSIM_CHECK(v[i].IsScalar(), path_of(key), ".", i, ": expected a name, got ", describe(v[i]));
    out.push_back(v[i].Scalar());
  }
  return out;
}

long Node::integer(const std::string& key) const {
  const YAML::Node v = required_scalar(*this, key, "an integer");
  const auto value = to_integer(v.Scalar());
  UROSIM_CHECK(value, path_of(key), ": expected an integer, got '", v.Scalar(), "'");
  return *value;
}

long Node::integer(const std::string& key, long fallback) const {
  return has(key) ? integer(key) : fallback;
}

bool Node::flag(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const std::string expected = "true or false (or yes/no, on/off)";
  std::string s = required_scalar(*this, key, expected).Scalar();
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  throw InputError(cat(path_of(key), ": expected ", expected, ", got '", node_[key].Scalar(), "'"));
}

std::optional<double> Node::quantity_or_word(const std::string& key, Dim dim,
                                             const std::string& word,
                                             std::optional<double> fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node v = required_scalar(*this, key, cat("'", word, "' or ", expected_quantity(dim)));
  if (v.Scalar() == word) return std::nullopt;
  try {
    return parse_quantity(v.Scalar(), dim, path_of(key));
  } catch (const InputError& e) {
    throw InputError(cat(e.what(), "; or the word '", word, "'"));
  }
}

std::vector<Node> Node::list(const std::string& key) const {
  if (!has(key)) return {};
  const YAML::Node v = node_[key];
  if (v.IsNull()) return {};
  UROSIM_CHECK(v.IsSequence(), path_of(key), ": expected a list (- item per line, or [a, b]), got ",
               describe(v));
  std::vector<Node> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    Node item(v[i], cat(path_of(key), ".", i));
    item.asked_ = asked_;
    out.push_back(std::move(item));
  }
  return out;
}

std::pair<std::string, Node> Node::single_entry() const {
  const std::string hint = "write it as '- name: {settings}'";
  if (!node_.IsMap()) {
    throw InputError(cat(path_, ": expected one entry such as '- contact: {}', got ",
                         describe(node_), "; ", hint));
  }
  if (node_.size() != 1) {
    std::vector<std::string> keys;
    for (const auto& kv : node_)
      keys.push_back(key_text(kv.first));
    const std::string got = keys.empty() ? "none" : cat(keys.size(), " (", join(keys), ")");
    throw InputError(
        cat(path_, ": expected exactly one entry, got ", got, "; ", hint, ", one per list item"));
  }
  const auto kv = node_.begin();
  const std::string name = key_text(kv->first);
  asked_->insert(path_of(name));
  const YAML::Node v = kv->second;
  UROSIM_CHECK(v.IsMap() || v.IsNull(), path_of(name), ": expected a map of settings, got ",
               describe(v), "; ", hint);
  Node out(v, path_of(name));
  out.asked_ = asked_;
  return {name, out};
}

void Node::done() const {
  if (!node_.IsMap()) return;
  // The keys asked of this map are the entries of the shared set one level below path_.
  const std::string prefix = path_.empty() ? "" : path_ + ".";
  std::vector<std::string> accepted;
  for (auto it = asked_->lower_bound(prefix); it != asked_->end() && it->starts_with(prefix);
       ++it) {
    const std::string rest = it->substr(prefix.size());
    if (rest.find('.') == std::string::npos) accepted.push_back(rest);
  }

  std::vector<std::string> problems;
  for (const auto& kv : node_) {
    const std::string key = key_text(kv.first);
    if (asked_->count(path_of(key))) continue;
    const std::string near = did_you_mean(key, accepted);
    problems.push_back(cat(path_of(key), ": unknown key",
                           near.empty() ? "" : cat("; did you mean '", near, "'?")));
  }
  if (problems.empty()) return;
  const std::string tail =
      accepted.empty() ? "this section takes no keys" : cat("accepted: ", join(accepted));
  // "; did you mean 'x'? accepted: ..." reads as a sentence; without a suggestion use "; ".
  const bool ends_with_question = problems.back().back() == '?';
  throw InputError(cat(join(problems, "; "), ends_with_question ? " " : "; ", tail));
}

// ---------------------------------------------------------------------------------------------
// Scene

namespace {

// `resolution: NAME` picks one of `resolutions: {NAME: {key.path: value, ...}}`: its entries are
// overrides, applied in order, then the command line's once more, so that --set wins over the
// preset it chose. `resolutions` is gone afterwards (the programs read the keys it set).
void apply_resolution(YAML::Node& doc, const std::vector<std::string>& overrides) {
  const YAML::Node presets = doc["resolutions"];
  if (!presets.IsDefined()) {
    UROSIM_CHECK(!doc["resolution"].IsDefined(),
                 "resolution: this scene names no resolutions (a resolutions: map of "
                 "presets) to choose from");
    return;
  }
  UROSIM_CHECK(presets.IsMap(),
               "resolutions: expected a map of named resolutions, each a map of "
               "key.path: value, got ",
               describe(presets));
  std::vector<std::string> names;
  for (const auto& kv : presets) {
    names.push_back(kv.first.Scalar());
    UROSIM_CHECK(kv.second.IsMap(), "resolutions.", names.back(),
                 ": expected a map of key.path: value, got ", describe(kv.second));
  }
  const YAML::Node chosen = doc["resolution"];
  UROSIM_CHECK(
      chosen.IsDefined() && chosen.IsScalar(),
      "resolution: a scene with resolutions: names the one it runs; accepted: ", join(names, ", "));
  const std::string name = chosen.Scalar();
  const YAML::Node preset = presets[name];
  UROSIM_CHECK(preset.IsDefined(), "resolution: '", name,
               "' is not one of the scene's resolutions; accepted: ", join(names, ", "));
  std::vector<std::string> entries;
  for (const auto& kv : preset) {
    YAML::Emitter value;
    value << YAML::Flow << kv.second;
    entries.push_back(cat(kv.first.Scalar(), "=", value.c_str()));
  }
  doc.remove("resolutions");
  for (const auto& e : entries)
    apply_override(doc, e);
  for (const auto& o : overrides)
    apply_override(doc, o);
}

}  // namespace

Scene Scene::load(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  UROSIM_CHECK(std::filesystem::is_regular_file(file), "scene file '", file.string(),
               "' not found");
  YAML::Node loaded;
  try {
    loaded = YAML::LoadFile(file.string());
  } catch (const YAML::ParserException& e) {
    throw InputError(cat("scene file '", file.string(), "' line ", e.mark.line + 1, ", column ",
                         e.mark.column + 1, ": YAML syntax error: ", e.msg));
  } catch (const YAML::BadFile&) {
    throw InputError(cat("scene file '", file.string(), "' cannot be read"));
  }
  UROSIM_CHECK(loaded.IsMap() || loaded.IsNull(), "scene file '", file.string(),
               "': expected a map of sections (fluid:, solid:, ...) at the top, got ",
               describe(loaded));

  Scene scene;
  scene.file_ = file;
  scene.doc_ = loaded.IsNull() ? YAML::Node(YAML::NodeType::Map) : deep_copy(loaded);
  for (const auto& o : overrides)
    apply_override(scene.doc_, o);
  // An override may have replaced the whole document with a non-map; reject it as the file would
  // be.
  UROSIM_CHECK(scene.doc_.IsMap(), "scene '", file.string(), "' is not a map after overrides");
  apply_resolution(scene.doc_, overrides);

  const YAML::Node& doc = scene.doc_;
  if (doc["scene"].IsDefined()) {
    UROSIM_CHECK(doc["scene"].IsScalar(), "scene: expected a name, got ", describe(doc["scene"]));
    scene.name_ = doc["scene"].Scalar();
  } else {
    scene.name_ = file.stem().string();
  }
  scene.hash_ = fnv1a_hex(scene.dump());
  return scene;
}

std::string Scene::dump() const {
  YAML::Emitter out;
  out << doc_;
  return cat(out.c_str(), "\n");
}

}  // namespace urosim
