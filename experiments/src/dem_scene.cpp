#include "benderlab/experiments/dem_scene.hpp"

#include "scene_tables.hpp"

#include "benderlab/dem/rods.hpp"

#include <cmath>
#include <stdexcept>

namespace benderlab::experiments {
namespace {

using dem::Vec;

template <int D> std::string_view layout() { return D == 2 ? "[x, z]" : "[x, y, z]"; }

template <int D> Vec<D> to_vec(const std::vector<double>& v) {
  Vec<D> out;
  for (int a = 0; a < D; ++a) out[a] = v[static_cast<std::size_t>(a)];
  return out;
}

template <int D> Vec<D> vector(StrictTable& t, std::string_view key) {
  return to_vec<D>(t.numbers(key, D, layout<D>()));
}

template <int D> Vec<D> vector_or_zero(StrictTable& t, std::string_view key) {
  const auto v = t.optional_numbers(key, D, layout<D>());
  return v ? to_vec<D>(*v) : Vec<D>::Zero();
}

// A direction (rod axis, wall normal), normalised here so that [1, 1] means 45 degrees.
template <int D> Vec<D> direction(StrictTable& t, std::string_view key) {
  const Vec<D> v = vector<D>(t, key);
  if (!(v.norm() > 0.0)) t.fail(key, "a direction must not be the zero vector");
  return v.normalized();
}

DemRunSettings read_run(StrictTable& t) {
  t.take_only({"dimension", "duration_s", "steps", "time_step_s", "time_step_fraction", "threads", "skin_m",
               "record_every_steps"});
  DemRunSettings run;
  const std::int64_t dimension = t.integer("dimension");
  if (dimension != 2 && dimension != 3) {
    t.fail("dimension", "must be 2 (pseudo-2-D, x-z plane) or 3, found " + std::to_string(dimension));
  }
  run.dimension = static_cast<int>(dimension);
  const auto duration = t.optional_number("duration_s");
  const auto steps = t.optional_integer("steps");
  if (duration.has_value() == steps.has_value()) t.fail_here("give exactly one of duration_s and steps");
  if (duration) {
    if (!(*duration > 0.0)) t.fail("duration_s", "must be > 0, found " + number_text(*duration));
    run.duration_s = *duration;
  } else {
    run.steps = positive_count(t, "steps", *steps);
  }
  read_system_settings(t, run.system);
  if (const auto every = t.optional_integer("record_every_steps")) {
    run.record_every_steps = positive_count(t, "record_every_steps", *every);
  }
  return run;
}

dem::InteractionParameters read_interactions(StrictTable& root) {
  dem::InteractionParameters p = read_material(root);
  p.background_damping_kg_s = non_negative_or(root, "background_damping_kg_s", 0.0);
  return p;
}

template <int D> dem::Box<D> read_box(StrictTable& root) {
  dem::Box<D> box;
  auto t = root.optional_table("box");
  if (!t) return box; // no periodic axis: the box bounds nothing
  t->take_only({"lower_m", "upper_m", "periodic"});
  box.lower_m = vector<D>(*t, "lower_m");
  box.upper_m = vector<D>(*t, "upper_m");
  for (int a = 0; a < D; ++a) {
    if (!(box.upper_m[a] > box.lower_m[a])) t->fail("upper_m", "must exceed lower_m on every axis");
  }
  if (const auto periodic = t->optional_bools("periodic", D, layout<D>())) {
    for (std::size_t a = 0; a < static_cast<std::size_t>(D); ++a) box.periodic[a] = (*periodic)[a];
  }
  return box;
}

// Engine checks that remain (after the ones here) name no place in the file: point at the table.
template <class Build> void at_table(const StrictTable& t, Build&& build) {
  try {
    build();
  } catch (const std::invalid_argument& e) {
    t.fail_here(e.what());
  }
}

template <int D> void add_sphere(StrictTable& t, dem::Particles<D>& particles) {
  t.take_only({"position_m", "velocity_m_s", "angular_velocity_rad_s", "radius_m", "density_kg_m3", "charge"});
  dem::SphereSpec<D> s;
  s.position_m = vector<D>(t, "position_m");
  s.velocity_m_s = vector_or_zero<D>(t, "velocity_m_s");
  if constexpr (D == 2) {
    s.angular_velocity_rad_s = t.optional_number("angular_velocity_rad_s").value_or(0.0); // omega_y
  } else {
    const auto w = t.optional_numbers("angular_velocity_rad_s", 3, "[x, y, z]");
    s.angular_velocity_rad_s = w ? to_vec<3>(*w) : Vec<3>::Zero();
  }
  s.radius_m = positive(t, "radius_m");
  s.density_kg_m3 = positive(t, "density_kg_m3");
  const std::int64_t charge = t.optional_integer("charge").value_or(0);
  if (charge < -1 || charge > 1) t.fail("charge", "must be -1, 0 or 1, found " + std::to_string(charge));
  s.charge = static_cast<std::int8_t>(charge);
  at_table(t, [&] { particles.add(s); });
}

template <int D> void add_rod(StrictTable& t, dem::SceneState<D>& s) {
  t.take_only({"centre_m", "axis", "sphere_count", "radius_m", "density_kg_m3", "overlap_m", "velocity_m_s",
               "charges"});
  const double bond_rest_overlap_m = s.parameters.bond_rest_overlap_m;
  if (!(bond_rest_overlap_m > 0.0)) {
    t.fail_here("rods need the top-level bond_rest_overlap_m > 0 (thesis: the sphere radius)");
  }
  dem::RodSpec<D> rod;
  rod.centre_m = vector<D>(t, "centre_m");
  rod.axis = direction<D>(t, "axis");
  if (const auto count = t.optional_integer("sphere_count")) {
    rod.sphere_count = static_cast<int>(positive_count(t, "sphere_count", *count));
  }
  rod.radius_m = positive(t, "radius_m");
  rod.density_kg_m3 = positive(t, "density_kg_m3");
  rod.overlap_m = non_negative_or(t, "overlap_m", bond_rest_overlap_m);
  if (!(rod.overlap_m < 2.0 * rod.radius_m)) {
    t.fail("overlap_m", "must be below the sphere diameter " + number_text(2.0 * rod.radius_m) + " m, found " +
                            number_text(rod.overlap_m));
  }
  rod.velocity_m_s = vector_or_zero<D>(t, "velocity_m_s");
  rod.charges = read_rod_charges(t, dem::RodCharges::none);
  at_table(t, [&] { dem::add_rod(rod, s.particles, s.bonds); });
}

template <int D> dem::Wall<D> read_wall(StrictTable& t, std::size_t index, const dem::Box<D>& box) {
  t.take_only({"name", "normal", "offset_m", "velocity_m_s", "times_s", "offsets_m"});
  dem::Wall<D> wall;
  wall.name = t.optional_string("name").value_or("wall " + std::to_string(index));
  wall.normal = direction<D>(t, "normal");
  for (int a = 0; a < D; ++a) {
    if (box.periodic[static_cast<std::size_t>(a)] && wall.normal[a] != 0.0) {
      t.fail("normal", "faces axis " + std::to_string(a) + ", which [box] makes periodic");
    }
  }
  wall.offset_m = t.number("offset_m");
  const auto velocity = t.optional_number("velocity_m_s");
  const auto times = t.optional_numbers("times_s", 0, "[t0, t1, ...]");
  const auto offsets = t.optional_numbers("offsets_m", 0, "[offset0, offset1, ...]");
  if (times.has_value() != offsets.has_value()) t.fail_here("times_s and offsets_m come together");
  if (times) {
    if (velocity) t.fail("velocity_m_s", "give either velocity_m_s or times_s + offsets_m, not both");
    if (times->size() < 2) t.fail("times_s", "a motion table needs at least two rows");
    if (times->size() != offsets->size()) {
      t.fail("offsets_m", "needs one offset per time (" + std::to_string(times->size()) + "), found " +
                              std::to_string(offsets->size()));
    }
    for (std::size_t k = 1; k < times->size(); ++k) {
      if (!((*times)[k] > (*times)[k - 1])) t.fail("times_s", "times must increase (entry " + std::to_string(k) + ")");
    }
    wall.motion.times_s = *times;
    wall.motion.offsets_m = *offsets;
  }
  wall.motion.velocity_m_s = velocity.value_or(0.0);
  at_table(t, [&] { dem::validate(wall); });
  return wall;
}

template <int D> dem::SceneState<D> read_state(StrictTable& root) {
  dem::SceneState<D> s;
  s.parameters = read_interactions(root);
  s.box = read_box<D>(root);
  for (StrictTable& t : root.table_array("sphere")) add_sphere<D>(t, s.particles);
  for (StrictTable& t : root.table_array("rod")) add_rod<D>(t, s);
  std::vector<StrictTable> walls = root.table_array("wall");
  for (std::size_t w = 0; w < walls.size(); ++w) s.walls.push_back(read_wall<D>(walls[w], w, s.box));
  if (s.particles.size() == 0) root.fail_here("no spheres: give [[sphere]] or [[rod]] tables");
  return s;
}

} // namespace

std::uint64_t run_steps(const DemRunSettings& run, double time_step_s) {
  // A duration that is a whole number of steps must not gain one from rounding.
  const double steps = run.steps > 0 ? static_cast<double>(run.steps)
                                     : std::ceil(run.duration_s / time_step_s * (1.0 - 1e-12));
  if (!(steps <= max_run_steps)) {
    const std::string what = run.steps > 0 ? "steps = " + std::to_string(run.steps)
                                           : "duration_s " + number_text(run.duration_s) + " s at a time step of " +
                                                 number_text(time_step_s) + " s is " + number_text(steps) + " steps";
    throw std::invalid_argument("run: " + what + ", more than the " + number_text(max_run_steps) +
                                " steps a run may take (days even for two spheres)");
  }
  return static_cast<std::uint64_t>(std::max(1.0, steps));
}

DemScene parse_dem_scene(std::string_view text, const std::filesystem::path& file) {
  StrictTable root(parse_toml(text, file));
  root.take_only({"title", "bond_rest_overlap_m", "background_damping_kg_s", "run", "box", "contact", "wall_contact",
                  "coulomb", "sphere", "rod", "wall"});
  DemScene scene;
  scene.file = file;
  scene.title = root.optional_string("title").value_or(file.stem().string());
  StrictTable run = required_table(root, "run");
  scene.run = read_run(run);
  if (scene.run.dimension == 2) {
    scene.state = read_state<2>(root);
  } else {
    scene.state = read_state<3>(root);
  }
  return scene;
}

DemScene load_dem_scene(const std::filesystem::path& file) {
  return parse_dem_scene(read_scene_file(file), file);
}

} // namespace benderlab::experiments
