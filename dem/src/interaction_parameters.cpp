#include "benderlab/dem/interaction_parameters.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace benderlab::dem {

InteractionParameters thesis_table_3_1(double coulomb_stiffness_n_m, double background_damping_kg_s) {
  constexpr double radius_m = 0.5e-6;
  constexpr double kn = 1e3;
  constexpr double gamma_n = 5.7e-8;
  constexpr double mu = 0.3;
  ContactParameters contact;
  contact.normal_stiffness_n_m = kn;
  contact.normal_damping_kg_s = gamma_n;
  contact.tangential_stiffness_n_m = 2.0 / 7.0 * kn;
  contact.tangential_damping_kg_s = 2.0 / 7.0 * gamma_n;
  contact.friction_coefficient = mu;
  contact.rolling_stiffness_n_m = 2.0 / 5.0 * kn;
  contact.rolling_damping_kg_s = 2.0 / 5.0 * gamma_n;
  contact.rolling_friction_coefficient = mu;

  InteractionParameters parameters;
  parameters.sphere_contact = contact;
  parameters.wall_contact = contact;
  parameters.coulomb = {coulomb_stiffness_n_m, radius_m};
  parameters.bond_rest_overlap_m = radius_m;
  parameters.background_damping_kg_s = background_damping_kg_s;
  return parameters;
}

namespace {

void require_non_negative(double value, const std::string& name, const char* unit) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    std::ostringstream msg;
    msg << name << " = " << value << " " << unit << " must be finite and >= 0";
    throw std::invalid_argument(msg.str());
  }
}

void validate_contact(const ContactParameters& c, const std::string& which) {
  require_non_negative(c.normal_stiffness_n_m, which + " normal stiffness", "N/m");
  if (!(c.normal_stiffness_n_m > 0.0)) {
    throw std::invalid_argument(which + " normal stiffness must be positive");
  }
  require_non_negative(c.normal_damping_kg_s, which + " normal damping", "kg/s");
  require_non_negative(c.tangential_stiffness_n_m, which + " tangential stiffness", "N/m");
  require_non_negative(c.tangential_damping_kg_s, which + " tangential damping", "kg/s");
  require_non_negative(c.friction_coefficient, which + " friction coefficient", "");
  require_non_negative(c.rolling_stiffness_n_m, which + " rolling stiffness", "N/m");
  require_non_negative(c.rolling_damping_kg_s, which + " rolling damping", "kg/s");
  require_non_negative(c.rolling_friction_coefficient, which + " rolling friction coefficient", "");
}

} // namespace

void validate(const InteractionParameters& p, bool has_walls) {
  validate_contact(p.sphere_contact, "sphere contact");
  if (has_walls) validate_contact(p.wall_contact, "wall contact");
  require_non_negative(p.coulomb.stiffness_n_m, "Coulombian stiffness", "N/m");
  require_non_negative(p.coulomb.range_m, "Coulombian range", "m");
  require_non_negative(p.bond_rest_overlap_m, "bond rest overlap", "m");
  require_non_negative(p.background_damping_kg_s, "background damping", "kg/s");
}

} // namespace benderlab::dem
