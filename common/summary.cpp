#include "common/summary.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string_view>

#include "common/error.hpp"

namespace urosim {
namespace {

// yaml-cpp keeps every scalar as text and forgets whether it was a string. Strings carry the
// non-specific tag "!" (what the parser gives a quoted scalar), so the writer can quote exactly
// those that a reader would otherwise take for a number, a bool or null (scene "001", an error
// "null").
const char* const kStringTag = "!";

std::string format_double(double v) {
  // PyYAML (YAML 1.1) only reads these spellings as floats; yaml-cpp reads them too.
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  std::array<char, 64> buf{};
  // The shortest text that reads back to the same double: scripts lose no bits.
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  UROSIM_ASSERT(ec == std::errc());
  std::string s(buf.data(), end);
  // "1000" would read back as an int and "1e+20" as a string in YAML 1.1: both need a dot.
  if (s.find('.') == std::string::npos) {
    const auto e = s.find('e');
    s.insert(e == std::string::npos ? s.size() : e, ".0");
  }
  return s;
}

YAML::Node string_node(const std::string& value) {
  YAML::Node n(value);
  n.SetTag(kStringTag);
  return n;
}

bool looks_like_non_string(const std::string& s) {
  if (s.empty()) return true;
  std::string lower(s);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::array<std::string_view, 14> words = {"~",    "null",  "true",  "false", "yes",
                                                         "no",   "on",    "off",   "y",     "n",
                                                         ".inf", "-.inf", "+.inf", ".nan"};
  if (std::find(words.begin(), words.end(), lower) != words.end()) return true;
  // Anything that starts like a number may parse as one under some schema (octal, hex, 1_000).
  const char c = s.front() == '-' || s.front() == '+' ? (s.size() > 1 ? s[1] : ' ') : s.front();
  return std::isdigit(static_cast<unsigned char>(c)) || c == '.';
}

void emit(YAML::Emitter& out, const YAML::Node& n);

// A section reads best on one line ("steps: {fluid: 10000, solid: 100000}") when it is short.
bool fits_on_one_line(const YAML::Node& map) {
  std::size_t chars = 0;
  for (const auto& kv : map) {
    if (kv.second.IsMap()) return false;
    chars += kv.first.Scalar().size() + 4;
    if (kv.second.IsSequence()) {
      for (const auto& item : kv.second) {
        if (!item.IsScalar()) return false;
        chars += item.Scalar().size() + 2;
      }
    } else {
      chars += kv.second.Scalar().size();
    }
  }
  return chars <= 80;
}

void emit(YAML::Emitter& out, const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      out << YAML::Null;
      break;
    case YAML::NodeType::Scalar:
      if (n.Tag() == kStringTag && looks_like_non_string(n.Scalar()))
        out << YAML::DoubleQuoted << n.Scalar();
      else
        out << n.Scalar();
      break;
    case YAML::NodeType::Sequence:
      out << YAML::Flow << YAML::BeginSeq;
      for (const auto& item : n)
        emit(out, item);
      out << YAML::EndSeq;
      break;
    case YAML::NodeType::Map:
      if (fits_on_one_line(n)) out << YAML::Flow;
      out << YAML::BeginMap;
      for (const auto& kv : n) {
        out << YAML::Key;
        emit(out, kv.first);
        out << YAML::Value;
        emit(out, kv.second);
      }
      out << YAML::EndMap;
      break;
  }
}

void write_atomically(const YAML::Node& doc, const std::filesystem::path& file) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  for (const auto& kv : doc) {
    out << YAML::Key;
    emit(out, kv.first);
    out << YAML::Value;
    emit(out, kv.second);
  }
  out << YAML::EndMap;
  if (!out.good()) throw RunError(cat("summary: cannot emit YAML: ", out.GetLastError()));

  auto tmp = file;
  tmp += ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << out.c_str() << '\n';
    f.close();
    if (!f) throw RunError(cat("summary: cannot write ", tmp, " (is the out dir writable?)"));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw RunError(cat("summary: cannot rename ", tmp, " to ", file, ": ", ec.message()));
}

// A side that died before writing its summary still has to show up as a failure in the merge.
YAML::Node load_or_failed(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) {
    YAML::Node n;
    n["status"] = "failed";
    n["error"] = string_node(
        cat("no ", file.filename().string(), ": that side died before writing its summary"));
    return n;
  }
  try {
    YAML::Node n = YAML::LoadFile(file.string());
    if (n.IsMap()) return n;
  } catch (const YAML::Exception& e) {
    YAML::Node n;
    n["status"] = "failed";
    n["error"] = string_node(cat("unreadable ", file.filename().string(), ": ", e.what()));
    return n;
  }
  YAML::Node n;
  n["status"] = "failed";
  n["error"] = string_node(cat(file.filename().string(), " is not a summary (not a YAML map)"));
  return n;
}

bool is_failed(const YAML::Node& doc) {
  return doc["status"] && doc["status"].IsScalar() && doc["status"].Scalar() == "failed";
}

bool same_scalar(const YAML::Node& x, const YAML::Node& y) {
  return x.IsScalar() && y.IsScalar() && x.Scalar() == y.Scalar();
}

// Merges `from` into `into`: maps key by key (the first file wins on a clash of scalars), lists
// as a union in order, so plots of both sides are listed.
void merge_into(YAML::Node into, const YAML::Node& from) {
  for (const auto& kv : from) {
    const std::string key = kv.first.Scalar();
    YAML::Node mine = into[key];
    if (!mine || mine.IsNull()) {
      into[key] = kv.second;
    } else if (mine.IsMap() && kv.second.IsMap()) {
      merge_into(mine, kv.second);
    } else if (mine.IsSequence() && kv.second.IsSequence()) {
      for (const auto& item : kv.second) {
        bool present = false;
        for (const auto& have : mine)
          present = present || same_scalar(have, item);
        if (!present) mine.push_back(item);
      }
    }
  }
}

}  // namespace

Summary::Summary(std::string scene) {
  doc_["scene"] = string_node(scene);
  set_ok();
}

void Summary::set_ok() {
  doc_["status"] = "ok";
  doc_["error"] = YAML::Node(YAML::NodeType::Null);
}

void Summary::set_failed(const std::string& why) {
  doc_["status"] = "failed";
  // One line, so that `grep error: summary.yaml` tells the whole story.
  std::string line = why;
  std::replace(line.begin(), line.end(), '\n', ' ');
  doc_["error"] = string_node(line);
}

bool Summary::failed() const {
  return is_failed(doc_);
}

void Summary::set_wall_seconds(double s) {
  doc_["wall_seconds"] = format_double(s);
}

void Summary::set(const std::string& section, const std::string& key, double value) {
  doc_[section][key] = format_double(value);
}

void Summary::set(const std::string& section, const std::string& key, long value) {
  doc_[section][key] = value;
}

void Summary::set(const std::string& section, const std::string& key, const std::string& value) {
  doc_[section][key] = string_node(value);
}

void Summary::set(const std::string& section, const std::string& key, bool value) {
  doc_[section][key] = value;
}

void Summary::set_list(const std::string& section, const std::string& key,
                       const std::vector<std::string>& values) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (const auto& v : values)
    list.push_back(string_node(v));
  doc_[section][key] = list;
}

void Summary::write(const std::filesystem::path& file) const {
  write_atomically(doc_, file);
}

void merge_summaries(const std::filesystem::path& a, const std::filesystem::path& b,
                     const std::filesystem::path& out) {
  const YAML::Node da = load_or_failed(a);
  const YAML::Node db = load_or_failed(b);

  YAML::Node merged;
  // The fixed head first, in the order every summary has it.
  // A side that died left no scene name: the other's, or null when neither wrote one.
  if (da["scene"])
    merged["scene"] = da["scene"];
  else if (db["scene"])
    merged["scene"] = db["scene"];
  else
    merged["scene"] = YAML::Node(YAML::NodeType::Null);
  std::vector<std::string> errors;
  for (const auto& d : {da, db})
    if (is_failed(d) && d["error"] && d["error"].IsScalar()) errors.push_back(d["error"].Scalar());
  if (is_failed(da) || is_failed(db)) {
    merged["status"] = "failed";
    std::string joined;
    for (const auto& e : errors)
      joined += (joined.empty() ? "" : "; ") + e;
    merged["error"] = joined.empty() ? YAML::Node("failed without a message") : YAML::Node(joined);
    merged["error"].SetTag(kStringTag);
  } else {
    merged["status"] = "ok";
    merged["error"] = YAML::Node(YAML::NodeType::Null);
  }
  // The run took as long as its slower side.
  double wall = -1;
  for (const auto& d : {da, db}) {
    if (!d["wall_seconds"]) continue;
    try {
      wall = std::max(wall, d["wall_seconds"].as<double>());
    } catch (const YAML::Exception&) {
      // A malformed time is no reason to lose the rest of the merge.
    }
  }
  if (wall >= 0) merged["wall_seconds"] = format_double(wall);

  // Made a map now: a default Node creates its storage lazily, and a copy taken before that
  // (merge_into's argument) would not share it.
  YAML::Node rest(YAML::NodeType::Map);
  for (const auto& d : {da, db}) {
    YAML::Node body(YAML::NodeType::Map);
    for (const auto& kv : d) {
      const std::string key = kv.first.Scalar();
      if (key != "scene" && key != "status" && key != "error" && key != "wall_seconds")
        body[key] = kv.second;
    }
    merge_into(rest, body);
  }
  for (const auto& kv : rest)
    merged[kv.first.Scalar()] = kv.second;

  write_atomically(merged, out);
}

double peak_memory_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) != 0) continue;
    const char* p = line.c_str() + 6;
    while (*p == ' ' || *p == '\t')
      ++p;
    long kb = 0;
    std::from_chars(p, line.c_str() + line.size(), kb);
    return static_cast<double>(kb) / 1024.0;
  }
  // Not Linux, or a sandbox hiding /proc: no number is better than a wrong one.
  return 0.0;
}

}  // namespace urosim
