#include "scene_tables.hpp"

namespace benderlab::experiments {
namespace {

// [contact] gives every sphere-sphere value (the normal stiffness is required); [wall_contact]
// starts from them and changes what it names.
dem::ContactParameters read_contact(StrictTable& t, const dem::ContactParameters* fallback) {
  t.take_only({"normal_stiffness_n_m", "normal_damping_kg_s", "tangential_stiffness_n_m", "tangential_damping_kg_s",
               "friction_coefficient", "rolling_stiffness_n_m", "rolling_damping_kg_s",
               "rolling_friction_coefficient"});
  dem::ContactParameters c = fallback ? *fallback : dem::ContactParameters{};
  if (!fallback || t.has("normal_stiffness_n_m")) c.normal_stiffness_n_m = positive(t, "normal_stiffness_n_m");
  c.normal_damping_kg_s = non_negative_or(t, "normal_damping_kg_s", c.normal_damping_kg_s);
  c.tangential_stiffness_n_m = non_negative_or(t, "tangential_stiffness_n_m", c.tangential_stiffness_n_m);
  c.tangential_damping_kg_s = non_negative_or(t, "tangential_damping_kg_s", c.tangential_damping_kg_s);
  c.friction_coefficient = non_negative_or(t, "friction_coefficient", c.friction_coefficient);
  c.rolling_stiffness_n_m = non_negative_or(t, "rolling_stiffness_n_m", c.rolling_stiffness_n_m);
  c.rolling_damping_kg_s = non_negative_or(t, "rolling_damping_kg_s", c.rolling_damping_kg_s);
  c.rolling_friction_coefficient =
      non_negative_or(t, "rolling_friction_coefficient", c.rolling_friction_coefficient);
  return c;
}

} // namespace

dem::InteractionParameters read_material(StrictTable& root) {
  dem::InteractionParameters p;
  StrictTable contact = required_table(root, "contact");
  p.sphere_contact = read_contact(contact, nullptr);
  auto wall_contact = root.optional_table("wall_contact");
  p.wall_contact = wall_contact ? read_contact(*wall_contact, &p.sphere_contact) : p.sphere_contact;
  if (auto coulomb = root.optional_table("coulomb")) {
    coulomb->take_only({"stiffness_n_m", "range_m"});
    p.coulomb.stiffness_n_m = positive(*coulomb, "stiffness_n_m");
    p.coulomb.range_m = positive(*coulomb, "range_m");
  }
  p.bond_rest_overlap_m = non_negative_or(root, "bond_rest_overlap_m", 0.0);
  return p;
}

dem::RodCharges read_rod_charges(StrictTable& t, dem::RodCharges fallback) {
  const auto given = t.optional_string("charges");
  if (!given) return fallback;
  const std::string& name = *given;
  if (name == "none") return dem::RodCharges::none;
  if (name == "all_negative") return dem::RodCharges::all_negative;
  if (name == "ends_positive") return dem::RodCharges::ends_positive;
  t.fail("charges", "expected \"none\", \"all_negative\" or \"ends_positive\", found \"" + name + "\"");
}

void read_system_settings(StrictTable& t, dem::SystemSettings& settings) {
  if (t.has("time_step_s")) settings.time_step_s = positive(t, "time_step_s");
  if (const auto fraction = t.optional_number("time_step_fraction")) {
    if (!(*fraction > 0.0 && *fraction < 1.0)) {
      t.fail("time_step_fraction", "must lie in (0, 1), found " + number_text(*fraction));
    }
    settings.time_step_fraction = *fraction;
  }
  if (const auto threads = t.optional_integer("threads")) {
    settings.threads = static_cast<int>(positive_count(t, "threads", *threads));
  }
  if (t.has("skin_m")) settings.skin_m = positive(t, "skin_m");
}

dem::RelaxationSettings read_relaxation(StrictTable& t) {
  t.take_only({"background_damping_kg_s", "kinetic_to_elastic", "repulsive_packing", "max_steps"});
  dem::RelaxationSettings s;
  s.background_damping_kg_s = non_negative_or(t, "background_damping_kg_s", s.background_damping_kg_s);
  s.kinetic_to_elastic = positive_or(t, "kinetic_to_elastic", s.kinetic_to_elastic);
  s.repulsive_packing = t.optional_bool("repulsive_packing").value_or(s.repulsive_packing);
  s.max_steps = optional_count(t, "max_steps", s.max_steps);
  return s;
}

} // namespace benderlab::experiments
