#include "solid/effects/registry.hpp"

#include "common/error.hpp"
#include "solid/effects/contact.hpp"
#include "solid/effects/contraction.hpp"
#include "solid/effects/external_pressure.hpp"
#include "solid/effects/fixed_nodes.hpp"
#include "solid/effects/gravity.hpp"
#include "solid/effects/intra_abdominal_pressure.hpp"
#include "solid/effects/prescribed_motion.hpp"

namespace urosim::solid {

namespace {
using Factory = std::unique_ptr<SolidEffect> (*)(const Node&, const SolidModel&);

template <typename T>
std::unique_ptr<SolidEffect> make(const Node& node, const SolidModel& model) {
  return std::make_unique<T>(node, model);
}

struct Entry {
  const char* name;
  Factory factory;
};

constexpr Entry kEffects[] = {
    {"fixed_nodes", &make<FixedNodes>},
    {"external_pressure", &make<ExternalPressure>},
    {"gravity", &make<Gravity>},
    {"prescribed_motion", &make<PrescribedMotion>},
    {"contact", &make<Contact>},
    {"contraction", &make<Contraction>},
    {"intra_abdominal_pressure", &make<IntraAbdominalPressure>},
};

template <typename Map>
std::string set_names(const Map& sets) {
  std::string s;
  for (const auto& [name, _] : sets)
    s += (s.empty() ? "" : ", ") + name;
  return s.empty() ? "(none)" : s;
}
}  // namespace

std::vector<std::string> solid_effect_names() {
  std::vector<std::string> names;
  for (const auto& e : kEffects)
    names.emplace_back(e.name);
  return names;
}

std::unique_ptr<SolidEffect> make_solid_effect(const std::string& name, const Node& node,
                                               const SolidModel& model) {
  for (const auto& e : kEffects)
    if (name == e.name) return e.factory(node, model);
  const auto names = solid_effect_names();
  const std::string near = did_you_mean(name, names);
  std::string list;
  for (const auto& n : names)
    list += (list.empty() ? "" : ", ") + n;
  throw InputError(cat(node.path(), ": unknown solid effect '", name, "'",
                       near.empty() ? "" : "; did you mean '" + near + "'?", "; accepted: ", list));
}

const std::vector<int>& find_node_set(const TetMesh& mesh, const std::string& set,
                                      const std::string& key) {
  const auto it = mesh.node_sets.find(set);
  UROSIM_CHECK(it != mesh.node_sets.end(), key, ": the mesh has no node set '", set,
               "'; it has: ", set_names(mesh.node_sets));
  return it->second;
}

const std::vector<std::array<int, 3>>& find_face_set(const TetMesh& mesh, const std::string& set,
                                                     const std::string& key) {
  const auto it = mesh.face_sets.find(set);
  UROSIM_CHECK(it != mesh.face_sets.end(), key, ": the mesh has no face set '", set,
               "'; it has: ", set_names(mesh.face_sets));
  return it->second;
}

}  // namespace urosim::solid
