#include "coupler/coupling_options.hpp"

#include "common/error.hpp"

namespace urosim::coupler {

CouplingOptions read_coupling(const Node& root) {
  CouplingOptions o;
  const std::optional<Node> c = root.optional_child("coupling");
  if (!c) return o;
  o.scheme = c->choice("scheme", {"explicit", "implicit"}, "implicit") == "explicit"
                 ? Scheme::kExplicit
                 : Scheme::kImplicit;
  if (c->has("substeps") && c->text("substeps") != "auto") {
    o.substeps = c->integer("substeps");
    UROSIM_CHECK(*o.substeps >= 1, c->path_of("substeps"), ": ", *o.substeps,
                 "; accepted: a whole number >= 1 or auto");
  }
  const auto only = [&](const char* key, Scheme scheme, const char* name) {
    UROSIM_CHECK(!c->has(key) || o.scheme == scheme, c->path_of(key), ": applies to scheme ", name,
                 " only");
  };
  only("robin", Scheme::kExplicit, "explicit");
  o.robin = c->quantity("robin", Dim::none, 0.0);
  UROSIM_CHECK(o.robin >= 0, c->path_of("robin"), ": ", o.robin,
               "; accepted: 0 (the wall's velocity) or a factor > 0 on the wall's mass (Robin)");
  only("extrapolation", Scheme::kExplicit, "explicit");
  for (const char* key : {"tolerance", "max_iterations", "relaxation", "acceleration", "reuse"})
    only(key, Scheme::kImplicit, "implicit");
  if (o.scheme == Scheme::kExplicit) {
    o.extrapolation = static_cast<int>(c->integer("extrapolation", 0));
    UROSIM_CHECK(o.extrapolation == 0 || o.extrapolation == 1, c->path_of("extrapolation"), ": ",
                 o.extrapolation, "; accepted: 0 (the last window's force), 1 (linear)");
  } else {
    o.tolerance = c->quantity("tolerance", Dim::none, o.tolerance);
    o.max_iterations = c->integer("max_iterations", o.max_iterations);
    o.relaxation = c->quantity("relaxation", Dim::none, o.relaxation);
    o.acceleration = c->choice("acceleration", {"iqn_ils", "aitken"}, "iqn_ils") == "aitken"
                         ? Acceleration::kAitken
                         : Acceleration::kQuasiNewton;
    UROSIM_CHECK(!c->has("reuse") || o.acceleration == Acceleration::kQuasiNewton,
                 c->path_of("reuse"), ": applies to acceleration iqn_ils only");
    o.reuse = static_cast<int>(c->integer("reuse", o.reuse));
    UROSIM_CHECK(o.reuse >= 0 && o.reuse <= 100, c->path_of("reuse"), ": ", o.reuse,
                 "; accepted: 0..100 past windows");
    UROSIM_CHECK(o.tolerance > 0, c->path_of("tolerance"), ": ", o.tolerance, "; must be > 0");
    UROSIM_CHECK(o.max_iterations >= 1, c->path_of("max_iterations"), ": ", o.max_iterations,
                 "; must be >= 1");
    UROSIM_CHECK(o.relaxation > 0 && o.relaxation <= 1, c->path_of("relaxation"), ": ",
                 o.relaxation, "; accepted: 0 < relaxation <= 1");
  }
  c->done();
  return o;
}

}  // namespace urosim::coupler
