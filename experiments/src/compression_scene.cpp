#include "benderlab/experiments/compression_scene.hpp"

#include "scene_tables.hpp"

#include <stdexcept>

namespace benderlab::experiments {
namespace {

dem::GasSettings read_specimen(StrictTable& t) {
  t.take_only({"rods", "sphere_count", "radius_m", "density_kg_m3", "charges", "void_ratio", "seed", "gap_m",
               "height_to_width", "laterally_periodic"});
  dem::GasSettings g;
  g.rod_count = static_cast<int>(optional_count(t, "rods", static_cast<std::uint64_t>(g.rod_count)));
  g.spheres_per_rod = static_cast<int>(optional_count(t, "sphere_count", static_cast<std::uint64_t>(g.spheres_per_rod)));
  g.radius_m = positive_or(t, "radius_m", g.radius_m);
  g.density_kg_m3 = positive_or(t, "density_kg_m3", g.density_kg_m3);
  g.charges = read_rod_charges(t, g.charges);
  g.void_ratio = positive_or(t, "void_ratio", g.void_ratio);
  g.seed = optional_seed(t, "seed", g.seed);
  g.gap_m = non_negative_or(t, "gap_m", g.gap_m);
  g.height_to_width = positive_or(t, "height_to_width", g.height_to_width);
  g.laterally_periodic = t.optional_bool("laterally_periodic").value_or(g.laterally_periodic);
  return g;
}

dem::IsotropicCompressionSettings read_isotropic(StrictTable& t) {
  t.take_only({"wall_speed_m_s", "interactions_per_rod", "background_damping_kg_s", "max_steps"});
  dem::IsotropicCompressionSettings s;
  s.wall_speed_m_s = positive_or(t, "wall_speed_m_s", s.wall_speed_m_s);
  s.interactions_per_rod = positive_or(t, "interactions_per_rod", s.interactions_per_rod);
  s.background_damping_kg_s = non_negative_or(t, "background_damping_kg_s", s.background_damping_kg_s);
  s.max_steps = optional_count(t, "max_steps", s.max_steps);
  return s;
}

// A leg must move away from the target of the leg before it (0 Pa before the first): a load
// above it, an unload below it; the first leg loads the relaxed specimen.
OedometerLeg read_leg(StrictTable& t, const std::vector<OedometerLeg>& before) {
  t.take_only({"load_to_pa", "unload_to_pa"});
  const bool load = t.has("load_to_pa");
  if (load == t.has("unload_to_pa")) t.fail_here("give exactly one of load_to_pa and unload_to_pa");
  const char* key = load ? "load_to_pa" : "unload_to_pa";
  OedometerLeg leg{load ? LegDirection::load : LegDirection::unload, positive(t, key)};
  if (before.empty() && !load) t.fail(key, "the path starts from the relaxed specimen: its first leg must load");
  const double previous = before.empty() ? 0.0 : before.back().target_stress_pa;
  if (load ? !(leg.target_stress_pa > previous) : !(leg.target_stress_pa < previous)) {
    t.fail(key, std::string("must be ") + (load ? "above" : "below") + " the previous target " +
                    number_text(previous) + " Pa, found " + number_text(leg.target_stress_pa) + " Pa");
  }
  return leg;
}

void read_oedometer(StrictTable& t, CompressionScene& scene) {
  t.take_only({"wall_step_m", "background_damping_kg_s", "far_coulomb_every_steps", "max_steps", "free_wall_steps",
               "path", "hold_points_pa"});
  dem::OneDimensionalSettings& s = scene.oedometer;
  s.wall_step_m = positive_or(t, "wall_step_m", s.wall_step_m);
  s.background_damping_kg_s = non_negative_or(t, "background_damping_kg_s", s.background_damping_kg_s);
  const std::uint64_t far_every = optional_count(t, "far_coulomb_every_steps", s.far_coulomb_every_steps);
  if (far_every > 1000) t.fail("far_coulomb_every_steps", "must be at most 1000, found " + std::to_string(far_every));
  s.far_coulomb_every_steps = static_cast<std::uint32_t>(far_every);
  s.max_steps = optional_count(t, "max_steps", s.max_steps);
  s.free_wall_steps = optional_count(t, "free_wall_steps", s.free_wall_steps);
  if (!t.has("path")) t.fail_here("path missing (required): [{ load_to_pa = ... }, { unload_to_pa = ... }, ...]");
  for (StrictTable& leg : t.table_array("path")) scene.path.push_back(read_leg(leg, scene.path));
  if (scene.path.empty()) t.fail("path", "needs at least one leg");
  const auto holds = t.optional_numbers("hold_points_pa", 0, "[stress0, stress1, ...]");
  if (!holds) return;
  for (std::size_t k = 0; k < holds->size(); ++k) {
    const double h = (*holds)[k];
    if (!(h > 0.0)) t.fail("hold_points_pa", "entry " + std::to_string(k) + " must be > 0, found " + number_text(h));
    if (k > 0 && !(h > (*holds)[k - 1])) t.fail("hold_points_pa", "stresses must increase (entry " + std::to_string(k) + ")");
    if (loading_leg_holding(scene.path, h) == scene.path.size()) {
      t.fail("hold_points_pa", "entry " + std::to_string(k) + ", " + number_text(h) +
                                   " Pa, lies on no loading leg of the path");
    }
  }
  scene.hold_points_pa = *holds;
}

void read_run(StrictTable& t, CompressionScene& scene) {
  t.take_only({"threads", "record_every_steps", "time_step_s", "time_step_fraction", "skin_m"});
  read_system_settings(t, scene.system);
  scene.record_every_steps = optional_count(t, "record_every_steps", scene.record_every_steps);
}

// The engine's own checks of the material and the rods' geometry, before any step runs.
void check_material(const StrictTable& root, const CompressionScene& scene) {
  try {
    dem::validate(scene.parameters);
    dem::straight_rod_area_m2(scene.specimen.spheres_per_rod, scene.specimen.radius_m,
                              scene.parameters.bond_rest_overlap_m);
  } catch (const std::invalid_argument& e) {
    root.fail_here(e.what());
  }
}

} // namespace

std::size_t loading_leg_holding(const std::vector<OedometerLeg>& path, double stress_pa) {
  for (std::size_t k = 0; k < path.size(); ++k) {
    const double from = k == 0 ? 0.0 : path[k - 1].target_stress_pa;
    if (path[k].direction == LegDirection::load && from < stress_pa && stress_pa <= path[k].target_stress_pa) return k;
  }
  return path.size();
}

CompressionScene parse_compression_scene(std::string_view text, const std::filesystem::path& file) {
  StrictTable root(parse_toml(text, file));
  root.take_only({"title", "bond_rest_overlap_m", "contact", "wall_contact", "coulomb", "specimen", "isotropic",
                  "relaxation", "oedometer", "run"});
  CompressionScene scene;
  scene.file = file;
  scene.title = root.optional_string("title").value_or(file.stem().string());
  scene.parameters = read_material(root);
  if (!(scene.parameters.bond_rest_overlap_m > 0.0)) {
    root.fail("bond_rest_overlap_m", "rods need bond_rest_overlap_m > 0 (thesis: the sphere radius)");
  }
  if (auto t = root.optional_table("specimen")) scene.specimen = read_specimen(*t);
  if (auto t = root.optional_table("isotropic")) scene.isotropic = read_isotropic(*t);
  scene.isotropic.height_to_width = scene.specimen.height_to_width; // the box keeps its shape
  if (auto t = root.optional_table("relaxation")) scene.relaxation = read_relaxation(*t);
  StrictTable oedometer = required_table(root, "oedometer");
  read_oedometer(oedometer, scene);
  if (auto t = root.optional_table("run")) read_run(*t, scene);
  check_material(root, scene);
  return scene;
}

CompressionScene load_compression_scene(const std::filesystem::path& file) {
  return parse_compression_scene(read_scene_file(file), file);
}

} // namespace benderlab::experiments
