// fluid.boundaries: the scene's words and entries turned into BoundaryConditions, every key and
// every region checked against its face.
#include <cmath>

#include "common/error.hpp"
#include "fluid/boundary_conditions.hpp"

namespace urosim::fluid {

namespace {

const std::vector<std::string> kFaces{"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"};
const std::vector<std::string> kWords{"periodic", "no_slip", "free_slip"};
const std::vector<std::string> kTypes{"pressure", "velocity", "no_slip", "free_slip"};

std::string accepted_forms() {
  return "accepted: periodic, no_slip, free_slip, {pressure: P}, {velocity: [u, v, w], profile: "
         "uniform|parabolic}, {no_slip: [u, v, w]} (a moving wall), a list of such with "
         "regions";
}

// A point given in 3D on face f: its two tangential coordinates, after checking it lies on the
// face's plane and inside its rectangle.
std::array<double, 2> on_face(const std::vector<double>& x, int f, const Grid& g,
                              const std::string& path, double margin = 0) {
  const int d = f / 2;
  const double plane = f % 2 == 0 ? g.lower[d] : g.upper[d];
  const double tol = 1e-9 * (g.upper[d] - g.lower[d]);
  UROSIM_CHECK(std::abs(x[d] - plane) <= tol, path, ": ", "xyz"[d], " = ", x[d],
               " cm is off the face ", kFaces[f], " (", "xyz"[d], " = ", plane,
               " cm); a region lies on its face");
  const auto t = tangential(d);
  for (int n : t)
    UROSIM_CHECK(x[n] - margin >= g.lower[n] - tol && x[n] + margin <= g.upper[n] + tol, path,
                 ": the region reaches ", "xyz"[n], " = ", margin > 0 ? x[n] - margin : x[n], "..",
                 x[n] + margin, " cm, outside the face ", kFaces[f], " (", "xyz"[n], " in [",
                 g.lower[n], ", ", g.upper[n], "] cm)");
  return {x[t[0]], x[t[1]]};
}

Region read_region(const Node& n, int f, const Grid& g) {
  Region r;
  r.path = n.path();
  if (n.raw().IsScalar()) {
    UROSIM_CHECK(n.raw().Scalar() == "lumen", n.path(), ": '", n.raw().Scalar(),
                 "' is not a region; accepted: lumen, {disc: {centre: [x, y, z], radius: r}} or "
                 "{polygon: [[x, y, z], ...]}");
    r.shape = Region::Shape::kLumen;
    return r;
  }
  if (auto disc = n.optional_child("disc")) {
    r.shape = Region::Shape::kDisc;
    r.radius = disc->quantity("radius", Dim::length);
    UROSIM_CHECK(r.radius > 0, disc->path_of("radius"), ": must be > 0 cm");
    r.centre = on_face(disc->quantities("centre", Dim::length, 3), f, g, disc->path_of("centre"),
                       r.radius);
    disc->done();
  } else if (n.has("polygon")) {
    r.shape = Region::Shape::kPolygon;
    const YAML::Node list = n.raw()["polygon"];
    UROSIM_CHECK(list.IsSequence() && list.size() >= 3, n.path_of("polygon"),
                 ": expected a list of at least 3 points [x, y, z] on the face");
    for (std::size_t i = 0; i < list.size(); ++i) {
      YAML::Node wrap;
      wrap["p"] = list[i];
      const Node point(wrap, cat(n.path_of("polygon"), ".", i));
      r.polygon.push_back(on_face(point.quantities("p", Dim::length, 3), f, g, point.path()));
    }
  } else {
    throw InputError(cat(n.path(),
                         ": expected lumen, {disc: {centre: [x, y, z], radius: r}} or "
                         "{polygon: [[x, y, z], ...]}"));
  }
  n.done();
  return r;
}

BoundaryEntry read_word(const std::string& word, const std::string& path) {
  BoundaryEntry e;
  if (word == "no_slip") {
    e.type = BcType::kNoSlip;
  } else if (word == "free_slip") {
    e.type = BcType::kFreeSlip;
  } else if (word == "periodic") {
    e.type = BcType::kPeriodic;
  } else {
    const std::string near = did_you_mean(word, kWords);
    throw InputError(cat(path, ": '", word, "' is not a boundary type",
                         near.empty() ? "" : cat("; did you mean '", near, "'?"), "; ",
                         accepted_forms()));
  }
  return e;
}

BoundaryEntry read_entry(const YAML::Node& y, const std::string& path, int f, const Grid& g,
                         bool with_region) {
  if (y.IsScalar()) return read_word(y.Scalar(), path);
  UROSIM_CHECK(y.IsMap(), path, ": expected a boundary type; ", accepted_forms());
  const Node n(y, path);
  BoundaryEntry e;
  int types = 0;
  for (const auto& t : kTypes)
    types += n.has(t) ? 1 : 0;
  UROSIM_CHECK(types == 1, path,
               ": expected exactly one of pressure, velocity, no_slip, "
               "free_slip, got ",
               types, "; ", accepted_forms());
  const int d = f / 2;
  if (n.has("pressure")) {
    e.type = BcType::kPressure;
    e.pressure = n.quantity("pressure", Dim::pressure);
  } else if (n.has("velocity")) {
    e.type = BcType::kVelocity;
    const auto v = n.quantities("velocity", Dim::velocity, 3);
    std::copy(v.begin(), v.end(), e.velocity.begin());
    e.parabolic = n.choice("profile", {"uniform", "parabolic"}, "uniform") == "parabolic";
  } else if (n.has("no_slip")) {
    e.type = BcType::kNoSlip;
    if (!n.raw()["no_slip"].IsScalar()) {
      const auto v = n.quantities("no_slip", Dim::velocity, 3);
      std::copy(v.begin(), v.end(), e.velocity.begin());
      UROSIM_CHECK(e.velocity[d] == 0, n.path_of("no_slip"), ": a wall moves along its face; its ",
                   "xyz"[d], " velocity must be 0, got ", e.velocity[d], " cm/s");
    }
  } else {
    e.type = BcType::kFreeSlip;
    n.has("free_slip");
  }
  if (n.has("region")) {
    UROSIM_CHECK(with_region, n.path_of("region"),
                 ": the last entry of a face is the rest of it and has no region");
    e.region = read_region(Node(n.raw()["region"], n.path_of("region")), f, g);
    UROSIM_CHECK(!(e.parabolic && (e.region.shape == Region::Shape::kPolygon ||
                                   e.region.shape == Region::Shape::kLumen)),
                 n.path_of("profile"), ": a parabolic profile needs the whole face or a disc");
  }
  n.done();
  return e;
}

}  // namespace

void resolve_lumen_regions(
    std::array<std::vector<BoundaryEntry>, 6>& faces, const Grid& g,
    const std::vector<std::function<bool(const std::array<double, 3>&)>>& lumens) {
  for (int f = 0; f < 6; ++f)
    for (auto& e : faces[f]) {
      if (e.region.shape != Region::Shape::kLumen) continue;
      const int d = f / 2;
      const auto t = tangential(d);
      const double plane = f % 2 == 0 ? g.lower[d] : g.upper[d];
      for (const auto& in : lumens) {
        auto on_face = [in, d, t, plane](double a, double b) {
          std::array<double, 3> x{};
          x[d] = plane;
          x[t[0]] = a;
          x[t[1]] = b;
          return in(x);
        };
        bool meets = false;
        for (int j = 0; j < g.cells[t[1]] && !meets; ++j)
          for (int i = 0; i < g.cells[t[0]] && !meets; ++i)
            meets = on_face(g.centre(t[0], i), g.centre(t[1], j));
        if (!meets) continue;
        e.region.lumen = on_face;
        break;
      }
      UROSIM_CHECK(e.region.lumen, e.region.path, ": no lumen meets the face ", kFaces[f],
                   " at a cell centre; accepted: a lumen that opens on it (a rigid_wall tube, duct "
                   "or ureter reaching the face, or a coupled solid's lumen whose end ring lies "
                   "within two cells of it)");
    }
}

std::array<std::vector<BoundaryEntry>, 6> read_boundary_entries(const Node& node, Grid& grid) {
  std::array<std::vector<BoundaryEntry>, 6> faces;
  const YAML::Node others = node.has("others") ? node.raw()["others"] : YAML::Node();
  for (int f = 0; f < 6; ++f) {
    const bool own = node.has(kFaces[f]);
    UROSIM_CHECK(own || others.IsDefined(), node.path_of(kFaces[f]),
                 ": missing; every face needs a condition (or give `others`); ", accepted_forms());
    const YAML::Node y = own ? node.raw()[kFaces[f]] : others;
    const std::string path = node.path_of(own ? kFaces[f] : "others");
    if (y.IsSequence()) {
      UROSIM_CHECK(y.size() >= 1, path, ": an empty list; ", accepted_forms());
      for (std::size_t i = 0; i < y.size(); ++i)
        faces[f].push_back(read_entry(y[i], cat(path, ".", i), f, grid, i + 1 < y.size()));
      for (std::size_t i = 0; i + 1 < y.size(); ++i)
        UROSIM_CHECK(
            faces[f][i].region.shape != Region::Shape::kWhole, cat(path, ".", i),
            ": every entry but the last needs a region (the last is the rest of the face)");
    } else {
      faces[f].push_back(read_entry(y, path, f, grid, false));
    }
    for (const auto& e : faces[f])
      UROSIM_CHECK(e.type != BcType::kPeriodic || faces[f].size() == 1, path,
                   ": periodic is a whole face, without regions");
  }
  for (int d = 0; d < 3; ++d) {
    const bool lo = faces[2 * d][0].type == BcType::kPeriodic;
    const bool hi = faces[2 * d + 1][0].type == BcType::kPeriodic;
    UROSIM_CHECK(lo == hi, node.path_of(kFaces[2 * d + (lo ? 1 : 0)]), ": ",
                 kFaces[2 * d + (lo ? 0 : 1)], " is periodic, so ", kFaces[2 * d + (lo ? 1 : 0)],
                 " must be periodic too");
    grid.periodic[d] = lo;
  }
  node.done();
  return faces;
}

}  // namespace urosim::fluid
