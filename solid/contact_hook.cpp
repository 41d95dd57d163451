// THE ONE PLACE where the diagnostics meet the contact effect (find_contact in
// ureter_diagnostics.hpp): the probes' contact pressure, the gap and the contact energy are read
// through a ContactView filled here. Until solid/effects/contact.hpp is in the tree this returns
// nullopt (probes then read 0 and the contact results are left out); once it is, the effect
// labelled "contact" is found by type and its per-step figures are viewed, not copied. When the
// Contact class is committed for good, the #if can go.
#include "solid/ureter_diagnostics.hpp"

#if __has_include("solid/effects/contact.hpp")
#include "solid/effects/contact.hpp"
#define UROSIM_HAVE_CONTACT 1
#endif

namespace urosim::solid {

std::optional<ContactView> find_contact([[maybe_unused]] const SolidSolver& solver) {
#ifdef UROSIM_HAVE_CONTACT
  for (const auto& e : solver.effects())
    if (const auto* c = dynamic_cast<const Contact*>(e.get()))
      return ContactView{c->faces(), c->face_force(), c->face_area(), c->min_signed_gap(),
                         c->contact_energy()};
#endif
  return std::nullopt;
}

}  // namespace urosim::solid
