/// Gmsh MSH 4.1 reader (ASCII and binary) and ASCII writer of mesh.hpp. The layout follows the
/// "MSH file format" chapter of the Gmsh reference manual, version 4.1.
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string_view>
#include <unordered_map>

#include "common/error.hpp"
#include "solid/mesh.hpp"

namespace urosim::solid {
namespace {

constexpr const char* kAccepted =
    "accepted: 4.1 ASCII or binary; re-export with Gmsh -format msh41";

/// A read position in the whole file, which serves ASCII and binary sections alike: binary
/// blocks sit between text section markers, so both are read from one byte buffer.
class MshCursor {
 public:
  MshCursor(std::string bytes, std::string file) : s_(std::move(bytes)), file_(std::move(file)) {}

  bool binary = false;
  bool swap_bytes = false;
  std::string section = "MeshFormat";

  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& what, const char* accepted = kAccepted) const {
    throw InputError(
        cat(file_, ": ", what, " in section $", section, " (byte ", pos_, "); ", accepted));
  }

  bool at_end() {
    skip_space();
    return pos_ >= s_.size();
  }

  std::string word() {
    skip_space();
    const size_t begin = pos_;
    while (pos_ < s_.size() && !is_space(s_[pos_]))
      ++pos_;
    if (begin == pos_) fail("unexpected end of file");
    return s_.substr(begin, pos_ - begin);
  }

  /// Binary data starts right after the newline that ends a section's marker or header line.
  void skip_line() {
    while (pos_ < s_.size() && s_[pos_] != '\n')
      ++pos_;
    if (pos_ < s_.size()) ++pos_;
  }

  std::string quoted() {
    skip_space();
    if (pos_ >= s_.size() || s_[pos_] != '"') fail("expected a quoted name");
    const size_t end = s_.find('"', pos_ + 1);
    if (end == std::string::npos) fail("unterminated quoted name");
    std::string name = s_.substr(pos_ + 1, end - pos_ - 1);
    pos_ = end + 1;
    return name;
  }

  long long ascii_int() {
    skip_space();
    long long v = 0;
    const auto [end, ec] = std::from_chars(s_.data() + pos_, s_.data() + s_.size(), v);
    if (ec != std::errc()) fail("expected an integer");
    pos_ = end - s_.data();
    return v;
  }

  double ascii_double() {
    skip_space();
    double v = 0;
    const auto [end, ec] = std::from_chars(s_.data() + pos_, s_.data() + s_.size(), v);
    if (ec != std::errc()) fail("expected a number");
    pos_ = end - s_.data();
    return v;
  }

  template <typename T>
  T raw() {
    if (s_.size() - pos_ < sizeof(T)) fail("unexpected end of file");
    std::array<char, sizeof(T)> b;
    std::memcpy(b.data(), s_.data() + pos_, sizeof(T));
    if (swap_bytes) std::reverse(b.begin(), b.end());
    pos_ += sizeof(T);
    return std::bit_cast<T>(b);
  }

  // Fields by their type in the format description: int is 4 bytes, size_t is the data size (8).
  long long get_int() { return binary ? raw<int32_t>() : ascii_int(); }
  long long get_size() { return binary ? static_cast<long long>(raw<uint64_t>()) : ascii_int(); }
  double get_double() { return binary ? raw<double>() : ascii_double(); }

  /// A count that sizes an allocation: a corrupt file must not ask for more items than bytes left.
  size_t get_count() {
    const long long n = get_size();
    if (n < 0 || static_cast<unsigned long long>(n) > s_.size() - pos_)
      fail(cat("implausible count ", n));
    return static_cast<size_t>(n);
  }

  void expect_end() {
    const std::string w = word();
    if (w != "$End" + section)
      fail(cat("expected $End", section, ", found '", w.substr(0, 40), "'"));
  }

  /// Sections this reader does not use ($Periodic, $NodeData, ...) may hold binary data, so they
  /// are skipped by searching for their end marker rather than by tokens.
  void skip_section() {
    const std::string marker = "$End" + section;
    const size_t at = s_.find(marker, pos_);
    if (at == std::string::npos) fail("missing " + marker);
    pos_ = at + marker.size();
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }
  void skip_space() {
    while (pos_ < s_.size() && is_space(s_[pos_]))
      ++pos_;
  }

  std::string s_;
  std::string file_;
  size_t pos_ = 0;
};

/// Nodes per element of the Gmsh element types (Gmsh manual, "MSH file format"); 0 = unknown.
int nodes_per_element(int type) {
  static constexpr int kNodes[] = {0, 2,  3,  4,  4, 8,  6,  5,  3,  6,  9, 10, 27, 18, 14, 1,
                                   8, 20, 15, 13, 9, 10, 12, 15, 15, 21, 4, 5,  6,  20, 35, 56};
  if (type >= 0 && type < static_cast<int>(std::size(kNodes))) return kNodes[type];
  if (type == 92) return 64;
  if (type == 93) return 125;
  return 0;
}

struct SortedTriple {
  std::array<int, 3> n;
  explicit SortedTriple(std::array<int, 3> f) : n(f) { std::sort(n.begin(), n.end()); }
  bool operator==(const SortedTriple&) const = default;
};
struct SortedTripleHash {
  size_t operator()(const SortedTriple& k) const {
    uint64_t h = static_cast<uint32_t>(k.n[0]);
    h = (h * 0x9E3779B97F4A7C15ULL) ^ static_cast<uint32_t>(k.n[1]);
    h = (h * 0x9E3779B97F4A7C15ULL) ^ static_cast<uint32_t>(k.n[2]);
    return static_cast<size_t>(h ^ (h >> 29));
  }
};

/// What the reader keeps between sections.
struct MshState {
  std::map<std::pair<int, int>, std::string> names;        // (dim, physical tag) -> name
  std::map<std::pair<int, int>, std::vector<int>> groups;  // (dim, entity tag) -> physicals
  std::unordered_map<long long, int> node_index;           // node tag -> 0-based index
  std::vector<std::pair<std::string, std::array<int, 3>>> triangles;  // face set, nodes
  std::map<int, size_t> skipped_3d;                                   // element type -> count
};

void read_mesh_format(MshCursor& in) {
  if (in.at_end() || in.word() != "$MeshFormat")
    throw InputError(
        cat(in.file(), ": not a Gmsh mesh (no $MeshFormat at the start); ", kAccepted));
  const std::string version = in.word();
  const long long type = in.ascii_int();
  const long long data_size = in.ascii_int();
  if (version != "4.1")
    throw InputError(cat(in.file(), ": MSH version ", version, type == 1 ? " binary" : " ASCII",
                         " found; ", kAccepted));
  if (type != 0 && type != 1) in.fail(cat("file type ", type, " (0 ASCII, 1 binary)"));
  if (type == 1) {
    if (data_size != 8) in.fail(cat("binary data size ", data_size, " (needs 8)"));
    in.skip_line();
    in.binary = true;
    const int32_t one = in.raw<int32_t>();
    if (one != 1) {
      if (std::bit_cast<uint32_t>(one) != 0x01000000u)
        in.fail(cat("endianness check int ", one, " (needs 1)"));
      in.swap_bytes = true;
    }
  }
  in.expect_end();
}

void read_physical_names(MshCursor& in, MshState& st) {
  // Always ASCII, also in binary files.
  const long long n = in.ascii_int();
  for (long long i = 0; i < n; ++i) {
    const int dim = static_cast<int>(in.ascii_int());
    const int tag = static_cast<int>(in.ascii_int());
    st.names[{dim, tag}] = in.quoted();
  }
  in.expect_end();
}

void read_entities(MshCursor& in, MshState& st) {
  if (in.binary) in.skip_line();
  std::array<size_t, 4> count;
  for (auto& c : count)
    c = in.get_count();
  for (int dim = 0; dim < 4; ++dim)
    for (size_t e = 0; e < count[dim]; ++e) {
      const int tag = static_cast<int>(in.get_int());
      for (int k = 0; k < (dim == 0 ? 3 : 6); ++k)
        in.get_double();  // point or bounding box
      const size_t num_physicals = in.get_count();
      auto& physicals = st.groups[{dim, tag}];
      for (size_t k = 0; k < num_physicals; ++k)
        physicals.push_back(std::abs(static_cast<int>(in.get_int())));
      if (dim > 0) {
        const size_t num_bounding = in.get_count();
        for (size_t k = 0; k < num_bounding; ++k)
          in.get_int();
      }
    }
  in.expect_end();
}

void read_nodes(MshCursor& in, MshState& st, TetMesh& mesh) {
  if (in.binary) in.skip_line();
  const size_t blocks = in.get_count();
  const size_t total = in.get_count();
  in.get_size();  // min and max tag: tags are mapped, so their range is not needed
  in.get_size();
  st.node_index.reserve(total);
  mesh.x.reserve(3 * total);
  std::vector<long long> tags;
  for (size_t b = 0; b < blocks; ++b) {
    const int dim = static_cast<int>(in.get_int());
    in.get_int();  // entity tag
    const bool parametric = in.get_int() != 0;
    const size_t n = in.get_count();
    tags.resize(n);
    for (auto& t : tags)
      t = in.get_size();
    for (long long t : tags) {
      const int index = mesh.num_nodes();
      if (!st.node_index.emplace(t, index).second)
        in.fail(cat("node tag ", t, " defined twice"), "accepted: unique node tags");
      for (int c = 0; c < 3; ++c)
        mesh.x.push_back(in.get_double());
      if (parametric)
        for (int c = 0; c < dim; ++c)
          in.get_double();
    }
  }
  in.expect_end();
}

void add_to_node_set(TetMesh& mesh, const std::string& name, const std::vector<int>& nodes) {
  auto& set = mesh.node_sets[name];
  set.insert(set.end(), nodes.begin(), nodes.end());
}

void read_elements(MshCursor& in, MshState& st, TetMesh& mesh) {
  if (in.binary) in.skip_line();
  const size_t blocks = in.get_count();
  in.get_size();  // total element count and tag range: not needed
  in.get_size();
  in.get_size();
  std::vector<int> nodes;
  std::vector<std::string> group_names;
  for (size_t b = 0; b < blocks; ++b) {
    const int dim = static_cast<int>(in.get_int());
    const int entity = static_cast<int>(in.get_int());
    const int type = static_cast<int>(in.get_int());
    const size_t n = in.get_count();
    const int per = nodes_per_element(type);
    if (per == 0) in.fail(cat("unknown element type ", type));
    group_names.clear();
    if (auto it = st.groups.find({dim, entity}); it != st.groups.end())
      for (int phys : it->second) {
        auto name = st.names.find({dim, phys});
        group_names.push_back(name != st.names.end() ? name->second : cat(phys));
      }
    if (dim == 3 && type != 4) st.skipped_3d[type] += n;
    for (size_t e = 0; e < n; ++e) {
      const long long element_tag = in.get_size();
      nodes.resize(per);
      for (int& node : nodes) {
        const long long tag = in.get_size();
        const auto found = st.node_index.find(tag);
        if (found == st.node_index.end())
          in.fail(cat("element ", element_tag, " references node ", tag,
                      ", which $Nodes does not define"),
                  "accepted: elements whose nodes are all in $Nodes (export the whole model, not "
                  "one partition)");
        node = found->second;
      }
      // Inverted tetrahedra are kept as written: check_mesh names them.
      if (type == 4) mesh.tets.push_back({nodes[0], nodes[1], nodes[2], nodes[3]});
      if (type == 2 && dim == 2)
        for (const auto& g : group_names)
          st.triangles.push_back({g, {nodes[0], nodes[1], nodes[2]}});
      for (const auto& g : group_names)
        add_to_node_set(mesh, g, nodes);
    }
  }
  in.expect_end();
}

/// Orders each group triangle so that its normal points away from the fourth node of the
/// tetrahedron it bounds: geometry decides, so files written with either winding read the same.
void orient_triangles(const MshState& st, TetMesh& mesh, const std::string& file) {
  constexpr int kNoTet = -1;
  std::unordered_map<SortedTriple, int, SortedTripleHash> owner;  // -> opposite node
  owner.reserve(st.triangles.size());
  for (const auto& [name, tri] : st.triangles)
    owner.emplace(SortedTriple(tri), kNoTet);
  if (!owner.empty())
    for (const auto& t : mesh.tets)
      for (int opposite = 0; opposite < 4; ++opposite) {
        std::array<int, 3> f;
        for (int k = 0, j = 0; k < 4; ++k)
          if (k != opposite) f[j++] = t[k];
        auto it = owner.find(SortedTriple(f));
        if (it != owner.end() && it->second == kNoTet) it->second = t[opposite];
      }
  auto p = [&](int n) { return &mesh.x[3 * static_cast<size_t>(n)]; };
  for (auto [name, tri] : st.triangles) {
    const int d = owner.at(SortedTriple(tri));
    UROSIM_CHECK(d != kNoTet, file, ": a triangle of physical group \"", name, "\" (nodes ",
                 tri[0] + 1, " ", tri[1] + 1, " ", tri[2] + 1,
                 ") is not a face of any tetrahedron; accepted: surface groups on faces of the "
                 "volume mesh (mesh the volume with its surfaces in Gmsh)");
    const double *a = p(tri[0]), *b = p(tri[1]), *c = p(tri[2]), *q = p(d);
    double u[3], v[3], w[3];
    for (int k = 0; k < 3; ++k) {
      u[k] = b[k] - a[k];
      v[k] = c[k] - a[k];
      w[k] = q[k] - a[k];
    }
    const double toward_tet = (u[1] * v[2] - u[2] * v[1]) * w[0] +
                              (u[2] * v[0] - u[0] * v[2]) * w[1] +
                              (u[0] * v[1] - u[1] * v[0]) * w[2];
    if (toward_tet > 0) std::swap(tri[1], tri[2]);
    mesh.face_sets[name].push_back(tri);
  }
}

std::string no_tets_message(const MshState& st, const std::string& file) {
  std::string found;
  for (const auto& [type, n] : st.skipped_3d)
    found += cat(" ", n, " of type ", type, ";");
  return cat(file, ": no tetrahedra (element type 4);", found.empty() ? "" : " found", found,
             " accepted: a volume mesh of 4-node tetrahedra (Gmsh: Mesh > 3D, element order 1)");
}

// Section rings travel as node sets "ring_0000", "ring_0001", ... (0D physical groups of point
// elements): plain Gmsh, so a file edited in Gmsh keeps them. The number orders them.
std::string ring_name(size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "ring_%04zu", k);
  return buf;
}

/// The number of a "ring_NNNN" name, or -1 for any other name.
long ring_number(const std::string& name) {
  constexpr std::string_view kPrefix = "ring_";
  if (name.size() <= kPrefix.size() || name.compare(0, kPrefix.size(), kPrefix) != 0) return -1;
  long v = 0;
  const char* begin = name.data() + kPrefix.size();
  const char* end = name.data() + name.size();
  const auto [stop, ec] = std::from_chars(begin, end, v);
  return ec == std::errc() && stop == end && *begin != '+' && *begin != '-' ? v : -1;
}

using V3 = std::array<double, 3>;
V3 sub3(const V3& a, const V3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot3(const V3& a, const V3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 cross3(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V3 unit3(const V3& a) {
  const double n = std::sqrt(dot3(a, a));
  return n > 0 ? V3{a[0] / n, a[1] / n, a[2] / n} : V3{0, 0, 0};
}
/// The part of `d` normal to the unit vector `t`.
V3 normal_part(const V3& d, const V3& t) {
  const double a = dot3(d, t);
  return {d[0] - a * t[0], d[1] - a * t[1], d[2] - a * t[2]};
}
V3 position(const TetMesh& m, int n) {
  return {m.x[3 * static_cast<size_t>(n)], m.x[3 * static_cast<size_t>(n) + 1],
          m.x[3 * static_cast<size_t>(n) + 2]};
}

/// `nodes` counter-clockwise about `t` around `c`, starting with the one nearest in angle to the
/// reference direction `e1` (unit, normal to t).
std::vector<int> by_angle(const TetMesh& m, const std::vector<int>& nodes, const V3& c, const V3& t,
                          const V3& e1) {
  const V3 e2 = cross3(t, e1);
  std::vector<std::pair<double, int>> key;
  key.reserve(nodes.size());
  for (int n : nodes) {
    const V3 d = sub3(position(m, n), c);
    key.emplace_back(std::atan2(dot3(d, e2), dot3(d, e1)), n);
  }
  if (key.empty()) return {};
  // The nearest to the reference starts (it sits at an angle of +-round-off on a swept mesh);
  // the others follow at their angle from it in [0, 2 pi).
  const auto first = std::min_element(key.begin(), key.end(), [](const auto& a, const auto& b) {
    return std::abs(a.first) < std::abs(b.first);
  });
  const double a0 = first->first;
  for (auto& [a, n] : key) {
    a = std::fmod(a - a0 + 4 * std::numbers::pi, 2 * std::numbers::pi);
    if (n == first->second) a = 0;
  }
  std::sort(key.begin(), key.end());
  std::vector<int> out;
  out.reserve(key.size());
  for (const auto& [a, n] : key)
    out.push_back(n);
  return out;
}

std::vector<int> intersect(const std::vector<int>& a, const std::vector<int>* b) {
  std::vector<int> out;
  if (b) std::set_intersection(a.begin(), a.end(), b->begin(), b->end(), std::back_inserter(out));
  return out;
}

/// Moves the ring_NNNN node sets into mesh.rings (see read_gmsh in mesh.hpp for what is rebuilt).
void rebuild_rings(TetMesh& mesh, const std::string& file) {
  std::vector<std::pair<long, std::string>> found;
  for (const auto& [name, nodes] : mesh.node_sets)
    if (const long k = ring_number(name); k >= 0) found.emplace_back(k, name);
  if (found.empty()) return;
  std::sort(found.begin(), found.end());
  UROSIM_CHECK(found.size() >= 2, file, ": one ring node set (\"", found[0].second,
               "\"); accepted: 2 or more ring_NNNN sets (sections along the line), or none");
  auto set_of = [&](const char* name) -> const std::vector<int>* {
    const auto it = mesh.node_sets.find(name);
    return it == mesh.node_sets.end() ? nullptr : &it->second;
  };
  const std::vector<int>* lumen = set_of("lumen") ? set_of("lumen") : set_of("inner");
  const std::vector<int>* outer = set_of("outer");

  mesh.rings.assign(found.size(), MeshRing{});
  for (size_t k = 0; k < found.size(); ++k) {
    MeshRing& r = mesh.rings[k];
    r.nodes = std::move(mesh.node_sets.at(found[k].second));
    mesh.node_sets.erase(found[k].second);
    UROSIM_CHECK(!r.nodes.empty(), file, ": ring node set \"", found[k].second,
                 "\" is empty; accepted: rings with nodes");
    V3 c{0, 0, 0};
    for (int n : r.nodes) {
      const V3 p = position(mesh, n);
      for (int i = 0; i < 3; ++i)
        c[i] += p[i];
    }
    for (int i = 0; i < 3; ++i)
      r.centre[i] = c[i] / static_cast<double>(r.nodes.size());
  }
  const size_t last = mesh.rings.size() - 1;
  for (size_t k = 0; k <= last; ++k) {
    MeshRing& r = mesh.rings[k];
    r.arc_length = k == 0 ? 0.0
                          : mesh.rings[k - 1].arc_length +
                                std::sqrt(dot3(sub3(r.centre, mesh.rings[k - 1].centre),
                                               sub3(r.centre, mesh.rings[k - 1].centre)));
    r.tangent = unit3(
        sub3(mesh.rings[std::min(k + 1, last)].centre, mesh.rings[k == 0 ? 0 : k - 1].centre));
    UROSIM_CHECK(r.tangent != (V3{0, 0, 0}), file, ": rings \"", found[k == 0 ? 0 : k - 1].second,
                 "\" and \"", found[std::min(k + 1, last)].second,
                 "\" have the same centre; accepted: ring sets in order along the line");
  }

  // The reference direction is carried from ring to ring (projected onto each plane), so that
  // lumen[j] is the same column on every ring of a swept mesh, whatever its node numbering.
  V3 ref{0, 0, 0};
  for (size_t k = 0; k <= last; ++k) {
    MeshRing& r = mesh.rings[k];
    const std::vector<int> on_lumen = intersect(r.nodes, lumen);
    const std::vector<int> on_outer = intersect(r.nodes, outer);
    ref = unit3(normal_part(ref, r.tangent));
    if (ref == V3{0, 0, 0}) {  // the first ring (or a line turned by a right angle)
      const int n0 = !on_lumen.empty() ? on_lumen[0] : !on_outer.empty() ? on_outer[0] : r.nodes[0];
      ref = unit3(normal_part(sub3(position(mesh, n0), r.centre), r.tangent));
      if (ref == V3{0, 0, 0})
        ref = unit3(cross3(r.tangent, std::abs(r.tangent[0]) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0}));
    }
    r.lumen = by_angle(mesh, on_lumen, r.centre, r.tangent, ref);
    r.outer = by_angle(mesh, on_outer, r.centre, r.tangent, ref);
  }
}

// The writer builds the file in memory with to_chars: locale-free, and the shortest text that
// reads back to the same double, so a write -> read round trip is exact.
void put_one(std::string& out, const std::string& v) {
  out += v;
}
void put_one(std::string& out, const char* v) {
  out += v;
}
void put_one(std::string& out, char v) {
  out += v;
}
void put_one(std::string& out, double v) {
  char buf[32];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
template <std::integral T>
void put_one(std::string& out, T v) {
  char buf[24];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
template <typename... Args>
void put(std::string& out, const Args&... args) {
  (put_one(out, args), ...);
}

}  // namespace

TetMesh read_gmsh(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  UROSIM_CHECK(stream, file.string(),
               ": cannot open the mesh file; accepted: an existing, "
               "readable Gmsh MSH 4.1 file (check the path in the scene)");
  std::string bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  MshCursor in(std::move(bytes), file.string());
  MshState st;
  TetMesh mesh;

  read_mesh_format(in);
  bool have_nodes = false;
  while (!in.at_end()) {
    const std::string marker = in.word();
    if (marker.size() < 2 || marker[0] != '$')
      in.fail(cat("expected a section, found '", marker.substr(0, 40), "'"));
    in.section = marker.substr(1);
    if (in.section == "PhysicalNames") {
      read_physical_names(in, st);
    } else if (in.section == "Entities") {
      read_entities(in, st);
    } else if (in.section == "Nodes") {
      read_nodes(in, st, mesh);
      have_nodes = true;
    } else if (in.section == "Elements") {
      // Element node tags refer to $Nodes, which the format puts first.
      if (!have_nodes) in.fail("$Elements before $Nodes");
      read_elements(in, st, mesh);
    } else {
      in.skip_section();
    }
  }
  UROSIM_CHECK(!mesh.tets.empty(), no_tets_message(st, file.string()));

  // Declared surface groups exist as sets even when empty, so a write -> read keeps them.
  for (const auto& [key, physicals] : st.groups)
    if (key.first == 2)
      for (int phys : physicals) {
        auto name = st.names.find({2, phys});
        const std::string n = name != st.names.end() ? name->second : cat(phys);
        mesh.face_sets[n];
        mesh.node_sets[n];
      }
  orient_triangles(st, mesh, file.string());
  for (auto& [name, nodes] : mesh.node_sets) {
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  }
  rebuild_rings(mesh, file.string());
  return mesh;
}

void write_gmsh(const std::filesystem::path& file, const TetMesh& mesh) {
  // Gmsh physical groups are made of elements, so the face sets are written as triangles, the
  // rings as point elements and the volume as tetrahedra; other node sets have no place in the
  // file and are dropped (a node set with a face set of its name is rebuilt from the triangles).
  for (const auto& [name, faces] : mesh.face_sets) {
    UROSIM_CHECK(name.find('"') == std::string::npos && name.find('\n') == std::string::npos,
                 file.string(), ": face set name '", name, "' cannot be a Gmsh physical name; ",
                 "accepted: names without quotes or line breaks");
    UROSIM_CHECK(ring_number(name) < 0, file.string(), ": face set name '", name,
                 "' would be read back as a section ring; accepted: names not of the form "
                 "ring_NNNN");
  }
  const int num_surfaces = static_cast<int>(mesh.face_sets.size());
  const int num_rings = static_cast<int>(mesh.rings.size());
  const int nn = mesh.num_nodes();
  std::string out;

  put(out, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n", num_rings + num_surfaces + 1,
      '\n');
  for (int k = 0; k < num_rings; ++k)
    put(out, "0 ", k + 1, " \"", ring_name(k), "\"\n");
  put(out, "3 1 \"solid\"\n");
  int tag = 1;
  for (const auto& [name, faces] : mesh.face_sets)
    put(out, "2 ", tag++, " \"", name, "\"\n");
  put(out, "$EndPhysicalNames\n");

  auto put_box = [&](auto&& for_each_node) {
    std::array<double, 6> box = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
    for_each_node([&](int n) {
      for (int c = 0; c < 3; ++c) {
        box[c] = std::min(box[c], mesh.x[3 * n + c]);
        box[c + 3] = std::max(box[c + 3], mesh.x[3 * n + c]);
      }
    });
    if (box[0] > box[3]) box = {0, 0, 0, 0, 0, 0};  // an empty set
    for (double v : box)
      put(out, ' ', v);
  };
  put(out, "$Entities\n", num_rings, " 0 ", num_surfaces, " 1\n");
  // A point entity has one position: the ring's centre.
  for (int k = 0; k < num_rings; ++k) {
    const auto& c = mesh.rings[k].centre;
    put(out, k + 1, ' ', c[0], ' ', c[1], ' ', c[2], " 1 ", k + 1, '\n');
  }
  tag = 1;
  for (const auto& [name, faces] : mesh.face_sets) {
    put(out, tag);
    put_box([&](auto&& f) {
      for (const auto& t : faces)
        for (int n : t)
          f(n);
    });
    put(out, " 1 ", tag++, " 0\n");
  }
  put(out, 1);
  put_box([&](auto&& f) {
    for (int n = 0; n < nn; ++n)
      f(n);
  });
  put(out, " 1 1 ", num_surfaces);
  for (int s = 1; s <= num_surfaces; ++s)
    put(out, ' ', s);
  put(out, "\n$EndEntities\n");

  // All nodes sit on the volume entity; the surface elements refer to them by tag.
  put(out, "$Nodes\n", nn > 0 ? 1 : 0, ' ', nn, ' ', nn > 0 ? 1 : 0, ' ', nn, '\n');
  if (nn > 0) {
    put(out, "3 1 0 ", nn, '\n');
    for (int n = 1; n <= nn; ++n)
      put(out, n, '\n');
    for (int n = 0; n < nn; ++n)
      put(out, mesh.x[3 * n], ' ', mesh.x[3 * n + 1], ' ', mesh.x[3 * n + 2], '\n');
  }
  put(out, "$EndNodes\n");

  size_t num_elements = mesh.tets.size();
  for (const auto& [name, faces] : mesh.face_sets)
    num_elements += faces.size();
  for (const auto& r : mesh.rings)
    num_elements += r.nodes.size();
  put(out, "$Elements\n", num_rings + num_surfaces + 1, ' ', num_elements, " 1 ", num_elements,
      '\n');
  size_t element = 1;
  put(out, "3 1 4 ", mesh.tets.size(), '\n');
  for (const auto& t : mesh.tets)
    put(out, element++, ' ', t[0] + 1, ' ', t[1] + 1, ' ', t[2] + 1, ' ', t[3] + 1, '\n');
  tag = 1;
  for (const auto& [name, faces] : mesh.face_sets) {
    put(out, "2 ", tag++, " 2 ", faces.size(), '\n');
    for (const auto& f : faces)
      put(out, element++, ' ', f[0] + 1, ' ', f[1] + 1, ' ', f[2] + 1, '\n');
  }
  for (int k = 0; k < num_rings; ++k) {  // element type 15: a 1-node point
    put(out, "0 ", k + 1, " 15 ", mesh.rings[k].nodes.size(), '\n');
    for (int n : mesh.rings[k].nodes)
      put(out, element++, ' ', n + 1, '\n');
  }
  put(out, "$EndElements\n");

  std::ofstream stream(file, std::ios::binary | std::ios::trunc);
  UROSIM_CHECK(stream, file.string(), ": cannot create the mesh file; accepted: a writable path");
  stream.write(out.data(), static_cast<std::streamsize>(out.size()));
  UROSIM_CHECK(stream, file.string(), ": writing the mesh failed (disk full?)");
}

}  // namespace urosim::solid
