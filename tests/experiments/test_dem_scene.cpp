// DEM scene files: what a file says arrives in the engine unchanged, and what is wrong in a file is
// reported at its line and column.
#include <catch2/catch.hpp>

#include "benderlab/dem/collision.hpp"
#include "benderlab/dem/rods.hpp"
#include "benderlab/experiments/dem_scene.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>

using namespace benderlab;
using experiments::DemScene;
using experiments::SceneError;

namespace {

const std::filesystem::path appendix_b =
    std::filesystem::path(BENDERLAB_TEST_DATA_DIR).parent_path().parent_path() / "experiments" / "appendix_b";

// A 3-D scene using every table; line numbers matter to the error tests below.
const std::string full_scene = R"(title = "every table"
bond_rest_overlap_m = 0.5e-6
background_damping_kg_s = 3.16e-9

[run]
dimension = 3
steps = 1000
time_step_s = 5.0e-11
threads = 1
skin_m = 1.0e-7
record_every_steps = 10

[box]
lower_m = [0.0, 0.0, 0.0]
upper_m = [2.0e-5, 1.0e-5, 3.0e-5]
periodic = [true, true, false]

[contact]
normal_stiffness_n_m = 1.0e3
normal_damping_kg_s = 5.7e-8
tangential_stiffness_n_m = 285.7
friction_coefficient = 0.3
rolling_stiffness_n_m = 400

[wall_contact]
friction_coefficient = 0.0

[coulomb]
stiffness_n_m = 40.0
range_m = 0.5e-6

[[sphere]]
position_m = [1.0e-6, 2.0e-6, 3.0e-6]
velocity_m_s = [0.1, 0.0, -0.2]
angular_velocity_rad_s = [0.0, 5.0, 0.0]
radius_m = 0.5e-6
density_kg_m3 = 2605
charge = -1

[[rod]]
centre_m = [1.0e-5, 5.0e-6, 1.0e-5]
axis = [3.0, 0.0, 4.0]
sphere_count = 5
radius_m = 0.5e-6
density_kg_m3 = 2605
charges = "ends_positive"

[[wall]]
name = "bottom"
normal = [0.0, 0.0, 1.0]
offset_m = 0.0

[[wall]]
name = "top"
normal = [0.0, 0.0, -1.0]
offset_m = -3.0e-5
times_s = [0.0, 1.0e-6]
offsets_m = [-3.0e-5, -2.9e-5]
)";

dem::SceneState<3> full_scene_by_hand() {
  dem::SceneState<3> s;
  s.parameters.sphere_contact = {1e3, 5.7e-8, 285.7, 0.0, 0.3, 400.0, 0.0, 0.0};
  s.parameters.wall_contact = s.parameters.sphere_contact;
  s.parameters.wall_contact.friction_coefficient = 0.0;
  s.parameters.coulomb = {40.0, 0.5e-6};
  s.parameters.bond_rest_overlap_m = 0.5e-6;
  s.parameters.background_damping_kg_s = 3.16e-9;
  s.box.lower_m = {0.0, 0.0, 0.0};
  s.box.upper_m = {2e-5, 1e-5, 3e-5};
  s.box.periodic = {true, true, false};
  dem::SphereSpec<3> sphere;
  sphere.position_m = {1e-6, 2e-6, 3e-6};
  sphere.velocity_m_s = {0.1, 0.0, -0.2};
  sphere.angular_velocity_rad_s = {0.0, 5.0, 0.0};
  sphere.radius_m = 0.5e-6;
  sphere.density_kg_m3 = 2605.0;
  sphere.charge = -1;
  s.particles.add(sphere);
  dem::RodSpec<3> rod;
  rod.centre_m = {1e-5, 5e-6, 1e-5};
  rod.axis = {0.6, 0.0, 0.8};
  rod.sphere_count = 5;
  rod.radius_m = 0.5e-6;
  rod.density_kg_m3 = 2605.0;
  rod.overlap_m = 0.5e-6; // the scene's bond rest overlap
  rod.charges = dem::RodCharges::ends_positive;
  dem::add_rod(rod, s.particles, s.bonds);
  dem::Wall<3> bottom;
  bottom.name = "bottom";
  bottom.normal = {0.0, 0.0, 1.0};
  dem::Wall<3> top;
  top.name = "top";
  top.normal = {0.0, 0.0, -1.0};
  top.offset_m = -3e-5;
  top.motion.times_s = {0.0, 1e-6};
  top.motion.offsets_m = {-3e-5, -2.9e-5};
  s.walls = {bottom, top};
  return s;
}

void check_same_contact(const dem::ContactParameters& a, const dem::ContactParameters& b) {
  CHECK(a.normal_stiffness_n_m == b.normal_stiffness_n_m);
  CHECK(a.normal_damping_kg_s == b.normal_damping_kg_s);
  CHECK(a.tangential_stiffness_n_m == b.tangential_stiffness_n_m);
  CHECK(a.tangential_damping_kg_s == b.tangential_damping_kg_s);
  CHECK(a.friction_coefficient == b.friction_coefficient);
  CHECK(a.rolling_stiffness_n_m == b.rolling_stiffness_n_m);
  CHECK(a.rolling_damping_kg_s == b.rolling_damping_kg_s);
  CHECK(a.rolling_friction_coefficient == b.rolling_friction_coefficient);
}

// The message of the SceneError that reading `text` (named scene.toml) throws.
std::string error_of(const std::string& text) {
  try {
    experiments::parse_dem_scene(text, "scene.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  FAIL("the scene was accepted");
  return {};
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

void check_refused(const std::string& text, const std::string& expected_part) {
  const std::string message = error_of(text);
  INFO("message: " << message);
  CHECK(message.find(expected_part) != std::string::npos);
}

} // namespace

TEST_CASE("a scene file gives the state built by hand through the engine API", "[experiments][scene]") {
  const DemScene scene = experiments::parse_dem_scene(full_scene, "scene.toml");
  CHECK(scene.title == "every table");
  CHECK(scene.run.dimension == 3);
  CHECK(scene.run.steps == 1000);
  CHECK(scene.run.system.time_step_s == 5e-11);
  CHECK(scene.run.system.skin_m == 1e-7);
  CHECK(scene.run.record_every_steps == 10);
  REQUIRE(std::holds_alternative<dem::SceneState<3>>(scene.state));
  const auto& read = std::get<dem::SceneState<3>>(scene.state);
  const dem::SceneState<3> hand = full_scene_by_hand();

  check_same_contact(read.parameters.sphere_contact, hand.parameters.sphere_contact);
  check_same_contact(read.parameters.wall_contact, hand.parameters.wall_contact);
  CHECK(read.parameters.coulomb.stiffness_n_m == hand.parameters.coulomb.stiffness_n_m);
  CHECK(read.parameters.coulomb.range_m == hand.parameters.coulomb.range_m);
  CHECK(read.parameters.bond_rest_overlap_m == hand.parameters.bond_rest_overlap_m);
  CHECK(read.parameters.background_damping_kg_s == hand.parameters.background_damping_kg_s);
  CHECK(read.box.lower_m == hand.box.lower_m);
  CHECK(read.box.upper_m == hand.box.upper_m);
  CHECK(read.box.periodic == hand.box.periodic);

  REQUIRE(read.particles.size() == 6);
  CHECK(read.particles.position == hand.particles.position);
  CHECK(read.particles.velocity == hand.particles.velocity);
  CHECK(read.particles.angular_velocity == hand.particles.angular_velocity);
  CHECK(read.particles.radius == hand.particles.radius);
  CHECK(read.particles.mass == hand.particles.mass);
  CHECK(read.particles.rod == hand.particles.rod);
  CHECK(read.particles.charge == hand.particles.charge);
  REQUIRE(read.bonds.size() == hand.bonds.size());
  for (std::size_t b = 0; b < read.bonds.size(); ++b) {
    CHECK(read.bonds[b].first == hand.bonds[b].first);
    CHECK(read.bonds[b].second == hand.bonds[b].second);
  }
  REQUIRE(read.walls.size() == 2);
  for (std::size_t w = 0; w < 2; ++w) {
    CHECK(read.walls[w].name == hand.walls[w].name);
    CHECK(read.walls[w].normal == hand.walls[w].normal);
    CHECK(read.walls[w].offset_m == hand.walls[w].offset_m);
    CHECK(read.walls[w].motion.velocity_m_s == hand.walls[w].motion.velocity_m_s);
    CHECK(read.walls[w].motion.times_s == hand.walls[w].motion.times_s);
    CHECK(read.walls[w].motion.offsets_m == hand.walls[w].motion.offsets_m);
  }
}

TEST_CASE("a pseudo-2-D scene reads [x, z] vectors and the spin about y", "[experiments][scene]") {
  const DemScene scene = experiments::parse_dem_scene(R"(
[run]
dimension = 2
duration_s = 1.0e-6
[contact]
normal_stiffness_n_m = 1.0e3
[[sphere]]
position_m = [1.0, -2.0]
velocity_m_s = [0.5, 0.25]
angular_velocity_rad_s = 3.0
radius_m = 0.5
density_kg_m3 = 1000
)",
                                                      "flat.toml");
  CHECK(scene.title == "flat");
  CHECK(scene.run.duration_s == 1e-6);
  CHECK(scene.run.system.time_step_s == 0.0); // chosen by the engine
  REQUIRE(std::holds_alternative<dem::SceneState<2>>(scene.state));
  const auto& p = std::get<dem::SceneState<2>>(scene.state).particles;
  CHECK(p.position[0] == dem::Vec<2>(1.0, -2.0));
  CHECK(p.velocity[0] == dem::Vec<2>(0.5, 0.25));
  CHECK(p.angular_velocity[0] == 3.0);
  CHECK(p.mass[0] == Approx(4.0 / 3.0 * std::numbers::pi * 0.125 * 1000.0).epsilon(1e-14));
  CHECK(experiments::run_steps(scene.run, 1e-7) == 10);
  CHECK(experiments::run_steps(scene.run, 3e-7) == 4); // rounded up: the run covers the duration
}

TEST_CASE("an unknown key is refused at its file line and column", "[experiments][scene]") {
  check_refused(replaced(full_scene, "normal_damping_kg_s", "normal_dampng_kg_s"),
                "scene.toml:20:1: contact.normal_dampng_kg_s: unknown key (contact takes normal_stiffness_n_m, "
                "normal_damping_kg_s,");
  check_refused(replaced(full_scene, "[coulomb]", "[coulombs]"), "scene.toml:28:2: coulombs: unknown key");
  check_refused(replaced(full_scene, "charges = ", "charge = "), "scene.toml:46:1: rod[0].charge: unknown key");
  // A misspelt required key is unknown, not missing: the message points at the typo.
  check_refused(replaced(full_scene, "radius_m = 0.5e-6\ndensity_kg_m3 = 2605\ncharge",
                         "radius_mm = 0.5e-6\ndensity_kg_m3 = 2605\ncharge"),
                "scene.toml:36:1: sphere[0].radius_mm: unknown key");
}

TEST_CASE("a vector of the wrong length is refused with what it should hold", "[experiments][scene]") {
  check_refused(replaced(full_scene, "[1.0e-6, 2.0e-6, 3.0e-6]", "[1.0e-6, 2.0e-6]"),
                "scene.toml:33:14: sphere[0].position_m: expected 3 numbers [x, y, z], found 2");
  check_refused(replaced(full_scene, "[true, true, false]", "[true, true]"),
                "scene.toml:16:12: box.periodic: expected 3 booleans [x, y, z], found 2");
}

TEST_CASE("a missing required key is reported at its table header", "[experiments][scene]") {
  check_refused(replaced(full_scene, "radius_m = 0.5e-6\ndensity_kg_m3 = 2605\ncharge", "charge"),
                "scene.toml:32:1: sphere[0].radius_m: missing (required)");
  check_refused(replaced(full_scene, "[contact]\nnormal_stiffness_n_m = 1.0e3\n", "[contact]\n"),
                "scene.toml:18:1: contact.normal_stiffness_n_m: missing (required)");
  check_refused(replaced(full_scene, "steps = 1000\n", ""),
                "scene.toml:5:1: run: give exactly one of duration_s and steps");
  check_refused(replaced(full_scene, "[[sphere]]", "[[spheres]]"), "spheres: unknown key");
}

TEST_CASE("a value of the wrong type or out of range is refused at the value", "[experiments][scene]") {
  check_refused(replaced(full_scene, "charge = -1", "charge = -1.0"),
                "scene.toml:38:10: sphere[0].charge: expected an integer, found a floating-point number");
  check_refused(replaced(full_scene, "charge = -1", "charge = 2"), "sphere[0].charge: must be -1, 0 or 1, found 2");
  check_refused(replaced(full_scene, "friction_coefficient = 0.3", "friction_coefficient = \"0.3\""),
                "scene.toml:22:24: contact.friction_coefficient: expected a number, found a string");
  check_refused(replaced(full_scene, "density_kg_m3 = 2605\ncharge", "density_kg_m3 = -2605\ncharge"),
                "scene.toml:37:17: sphere[0].density_kg_m3: must be > 0, found -2605");
  check_refused(replaced(full_scene, "dimension = 3", "dimension = 4"), "scene.toml:6:13: run.dimension: must be 2");
  check_refused(replaced(full_scene, "\"ends_positive\"", "\"positive\""), "rod[0].charges: expected \"none\"");
  check_refused(replaced(full_scene, "[0.0, 1.0e-6]", "[1.0e-6, 0.0]"), "wall[1].times_s: times must increase");
  check_refused(replaced(full_scene, "normal = [0.0, 0.0, 1.0]", "normal = [1.0, 0.0, 0.0]"),
                "wall[0].normal: faces axis 0, which [box] makes periodic");
  check_refused("[run]\ndimension = = 3\n", "scene.toml:2:");
}

TEST_CASE("every Appendix B scene loads and matches thesis Tables B1 and B2", "[experiments][scene]") {
  // Table B1/B2: F_Coul,max (sign: repulsion +, attraction -) and F_range; kCoul = F_max / F_range.
  struct Case {
    double f_max;
    double range;
  };
  const std::map<std::string, Case> tables = {
      {"no_charge", {0.0, 0.0}},           {"repulsion_k10", {10.0, 1.0}},      {"repulsion_k20", {20.0, 1.0}},
      {"repulsion_k30", {30.0, 1.0}},      {"attraction_k10", {-10.0, 1.0}},    {"attraction_k20", {-20.0, 1.0}},
      {"attraction_k30", {-30.0, 1.0}},    {"repulsion_range_05", {5.0, 0.5}},  {"repulsion_range_2", {20.0, 2.0}},
      {"attraction_range_05", {-5.0, 0.5}}, {"attraction_range_2", {-20.0, 2.0}}};
  std::size_t found = 0;
  for (const auto& entry : std::filesystem::directory_iterator(appendix_b)) {
    if (entry.path().extension() != ".toml") continue;
    ++found;
    const std::string name = entry.path().stem().string();
    INFO(name);
    REQUIRE(tables.count(name) == 1);
    const Case& expected = tables.at(name);
    const DemScene scene = experiments::load_dem_scene(entry.path());
    REQUIRE(std::holds_alternative<dem::SceneState<3>>(scene.state));
    const auto& s = std::get<dem::SceneState<3>>(scene.state);
    CHECK(s.parameters.sphere_contact.normal_stiffness_n_m == 1e6);
    CHECK(s.parameters.sphere_contact.friction_coefficient == 1.0);
    CHECK(s.parameters.sphere_contact.normal_damping_kg_s == 0.0); // undamped: a symmetric energy path
    REQUIRE(s.particles.size() == 2);
    for (std::size_t i = 0; i < 2; ++i) {
      CHECK(s.particles.radius[i] == 1.0);
      CHECK(s.particles.mass[i] == Approx(1.0).epsilon(1e-12));
    }
    const double gap = (s.particles.position[1] - s.particles.position[0]).norm() - 2.0;
    CHECK(gap > 2.0); // beyond the largest range of the tables
    CHECK((s.particles.velocity[0] - s.particles.velocity[1]).norm() == 10.0);
    const int charge_product = s.particles.charge[0] * s.particles.charge[1];
    CHECK(charge_product == (expected.f_max > 0.0 ? 1 : expected.f_max < 0.0 ? -1 : 0));
    CHECK(s.parameters.coulomb.range_m == expected.range);
    CHECK(charge_product * s.parameters.coulomb.stiffness_n_m * s.parameters.coulomb.range_m ==
          Approx(expected.f_max).margin(1e-12));
  }
  CHECK(found == tables.size());
}
