#include "benderlab/experiments/cell_scene.hpp"

#include "scene_tables.hpp"

#include <stdexcept>

namespace benderlab::experiments {
namespace {

dem::SphereCellSettings read_cell(StrictTable& t) {
  t.take_only({"spheres", "radius_m", "smallest_radius_m", "fuller_exponent", "density_kg_m3", "charge",
               "void_ratio", "gap_m", "seed"});
  dem::SphereCellSettings c;
  c.sphere_count = static_cast<int>(optional_count(t, "spheres", static_cast<std::uint64_t>(c.sphere_count)));
  c.radius_m = positive_or(t, "radius_m", c.radius_m);
  c.smallest_radius_m = positive_or(t, "smallest_radius_m", c.smallest_radius_m);
  if (t.has("smallest_radius_m") && !(c.smallest_radius_m < c.radius_m)) {
    t.fail("smallest_radius_m", "must be below radius_m = " + number_text(c.radius_m) + " m, found " +
                                    number_text(c.smallest_radius_m));
  }
  c.fuller_exponent = positive_or(t, "fuller_exponent", c.fuller_exponent);
  if (!(c.fuller_exponent < 3.0)) t.fail("fuller_exponent", "must lie in (0, 3), found " + number_text(c.fuller_exponent));
  c.density_kg_m3 = positive_or(t, "density_kg_m3", c.density_kg_m3);
  if (const auto q = t.optional_integer("charge")) {
    if (*q < -1 || *q > 1) t.fail("charge", "must be -1, 0 or 1, found " + std::to_string(*q));
    c.charge = static_cast<int>(*q);
  }
  c.void_ratio = positive_or(t, "void_ratio", c.void_ratio);
  c.gap_m = non_negative_or(t, "gap_m", c.gap_m);
  c.seed = optional_seed(t, "seed", c.seed);
  return c;
}

dem::CellIsotropicSettings read_isotropic(StrictTable& t) {
  t.take_only({"strain_rate_1_s", "spring_energy_target_j", "background_damping_kg_s", "max_steps"});
  dem::CellIsotropicSettings s;
  s.strain_rate_1_s = positive_or(t, "strain_rate_1_s", s.strain_rate_1_s);
  s.spring_energy_target_j = positive_or(t, "spring_energy_target_j", s.spring_energy_target_j);
  s.background_damping_kg_s = non_negative_or(t, "background_damping_kg_s", s.background_damping_kg_s);
  s.max_steps = optional_count(t, "max_steps", s.max_steps);
  return s;
}

dem::CellOedometerSettings read_oedometer(StrictTable& t) {
  t.take_only({"strain_rate_1_s", "vertical_strain", "background_damping_kg_s", "max_steps"});
  dem::CellOedometerSettings s;
  s.strain_rate_1_s = positive_or(t, "strain_rate_1_s", s.strain_rate_1_s);
  s.vertical_strain = positive_or(t, "vertical_strain", s.vertical_strain);
  if (!(s.vertical_strain < 1.0)) t.fail("vertical_strain", "must be below 1, found " + number_text(s.vertical_strain));
  s.background_damping_kg_s = non_negative_or(t, "background_damping_kg_s", s.background_damping_kg_s);
  s.max_steps = optional_count(t, "max_steps", s.max_steps);
  return s;
}

} // namespace

CellScene parse_cell_scene(std::string_view text, const std::filesystem::path& file) {
  StrictTable root(parse_toml(text, file));
  root.take_only({"title", "bond_rest_overlap_m", "contact", "wall_contact", "coulomb", "cell", "isotropic",
                  "relaxation", "oedometer", "run"});
  CellScene scene;
  scene.file = file;
  scene.title = root.optional_string("title").value_or(file.stem().string());
  scene.parameters = read_material(root);
  if (root.has("bond_rest_overlap_m")) root.fail("bond_rest_overlap_m", "a cell of lone spheres has no bonds");
  if (root.has("wall_contact")) root.fail("wall_contact", "a periodic cell has no walls");
  if (auto t = root.optional_table("cell")) scene.cell = read_cell(*t);
  if (auto t = root.optional_table("isotropic")) scene.isotropic = read_isotropic(*t);
  if (auto t = root.optional_table("relaxation")) scene.relaxation = read_relaxation(*t);
  if (auto t = root.optional_table("oedometer")) scene.oedometer = read_oedometer(*t);
  if (auto t = root.optional_table("run")) {
    t->take_only({"threads", "record_every_steps", "time_step_s", "time_step_fraction", "skin_m"});
    read_system_settings(*t, scene.system);
    scene.record_every_steps = optional_count(*t, "record_every_steps", scene.record_every_steps);
  }
  try {
    dem::validate(scene.parameters, false);
  } catch (const std::invalid_argument& e) {
    root.fail_here(e.what());
  }
  return scene;
}

CellScene load_cell_scene(const std::filesystem::path& file) { return parse_cell_scene(read_scene_file(file), file); }

} // namespace benderlab::experiments
