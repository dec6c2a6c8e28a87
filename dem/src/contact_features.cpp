#include "benderlab/dem/contact_features.hpp"

namespace benderlab::dem {

std::string ContactFeatures::describe() const {
  std::string text = "normal";
  if (tangential) text += " + tangential";
  if (rolling) text += " + rolling";
  if (charges) text += " + charges";
  return text;
}

ContactFeatures features_for_spheres(const ContactParameters& contact, const CoulombParameters& coulomb,
                                bool any_charged_sphere) {
  ContactFeatures f = features_for_walls(contact);
  f.charges = any_charged_sphere && coulomb.stiffness_n_m > 0.0 && coulomb.range_m > 0.0;
  return f;
}

ContactFeatures features_for_walls(const ContactParameters& contact) {
  ContactFeatures f;
  f.tangential = contact.tangential_stiffness_n_m > 0.0;
  f.rolling = contact.rolling_stiffness_n_m > 0.0;
  return f;
}

} // namespace benderlab::dem
