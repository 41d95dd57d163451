// THE ONE PLACE where the diagnostics meet the contact effect (find_contact in
// ureter_diagnostics.hpp): the probes' contact pressure, the gap and the contact energy are read
// through a ContactView of the effect's per-step figures (viewed, not copied). Another contact
// model would be hooked in here, and nowhere else.
#include "solid/effects/contact.hpp"
#include "solid/ureter_diagnostics.hpp"

namespace urosim::solid {

std::optional<ContactView> find_contact(const SolidSolver& solver) {
  for (const auto& e : solver.effects())
    if (const auto* c = dynamic_cast<const Contact*>(e.get()))
      return ContactView{c->faces(), c->face_force(), c->face_area(), c->min_signed_gap(),
                         c->contact_energy()};
  return std::nullopt;
}

}  // namespace urosim::solid
