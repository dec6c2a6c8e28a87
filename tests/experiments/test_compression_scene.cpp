// Compression scene files: what a file says arrives in the stage settings unchanged, what it leaves
// out keeps the stages' defaults (Table 3.1), and a bad key or path entry is reported at its line.
#include <catch2/catch.hpp>

#include "benderlab/experiments/compression_scene.hpp"

#include <string>

using namespace benderlab;
using experiments::CompressionScene;
using experiments::LegDirection;
using experiments::SceneError;

namespace {

// Every key; line numbers matter to the error tests below.
const std::string full_scene = R"(title = "every key"
bond_rest_overlap_m = 0.4e-6

[contact]
normal_stiffness_n_m = 2.0e3
normal_damping_kg_s = 5.0e-8
tangential_stiffness_n_m = 500.0
friction_coefficient = 0.5

[wall_contact]
friction_coefficient = 0.0

[coulomb]
stiffness_n_m = 40.0
range_m = 0.6e-6

[specimen]
rods = 30
sphere_count = 11
radius_m = 0.6e-6
density_kg_m3 = 2000.0
charges = "all_negative"
void_ratio = 15.0
seed = 7
gap_m = 0.3e-6

[isotropic]
wall_speed_m_s = 2.5
interactions_per_rod = 3.5
background_damping_kg_s = 1.0e-9
max_steps = 1000000

[relaxation]
background_damping_kg_s = 2.0e-9
kinetic_to_elastic = 1.0e-4
max_steps = 2000000

[oedometer]
wall_step_m = 3.0e-11
background_damping_kg_s = 4.0e-10
max_steps = 3000000
path = [{ load_to_pa = 100e3 }, { unload_to_pa = 10e3 }, { load_to_pa = 300e3 }]
hold_points_pa = [50e3, 100e3, 200e3]

[run]
threads = 2
record_every_steps = 500
time_step_fraction = 0.01
skin_m = 1.0e-7
)";

// The least a scene must say: the contact stiffness, the rods' bond overlap and a path.
const std::string minimal_scene = R"(bond_rest_overlap_m = 0.5e-6
[contact]
normal_stiffness_n_m = 1.0e3
[oedometer]
path = [{ load_to_pa = 50e3 }]
)";

CompressionScene parse(const std::string& text) { return experiments::parse_compression_scene(text, "scene.toml"); }

// `full_scene` with the text `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = full_scene;
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

} // namespace

TEST_CASE("a compression scene file gives the settings it names", "[experiments][compression]") {
  const CompressionScene s = parse(full_scene);
  CHECK(s.title == "every key");
  CHECK(s.parameters.bond_rest_overlap_m == 0.4e-6);
  CHECK(s.parameters.background_damping_kg_s == 0.0);
  CHECK(s.parameters.sphere_contact.normal_stiffness_n_m == 2.0e3);
  CHECK(s.parameters.sphere_contact.normal_damping_kg_s == 5.0e-8);
  CHECK(s.parameters.sphere_contact.tangential_stiffness_n_m == 500.0);
  CHECK(s.parameters.sphere_contact.friction_coefficient == 0.5);
  CHECK(s.parameters.wall_contact.friction_coefficient == 0.0);
  CHECK(s.parameters.wall_contact.normal_stiffness_n_m == 2.0e3); // from [contact]
  CHECK(s.parameters.coulomb.stiffness_n_m == 40.0);
  CHECK(s.parameters.coulomb.range_m == 0.6e-6);

  CHECK(s.specimen.rod_count == 30);
  CHECK(s.specimen.spheres_per_rod == 11);
  CHECK(s.specimen.radius_m == 0.6e-6);
  CHECK(s.specimen.density_kg_m3 == 2000.0);
  CHECK(s.specimen.charges == dem::RodCharges::all_negative);
  CHECK(s.specimen.void_ratio == 15.0);
  CHECK(s.specimen.seed == 7);
  CHECK(s.specimen.gap_m == 0.3e-6);

  CHECK(s.isotropic.wall_speed_m_s == 2.5);
  CHECK(s.isotropic.interactions_per_rod == 3.5);
  CHECK(s.isotropic.background_damping_kg_s == 1.0e-9);
  CHECK(s.isotropic.max_steps == 1'000'000);
  CHECK(s.relaxation.background_damping_kg_s == 2.0e-9);
  CHECK(s.relaxation.kinetic_to_elastic == 1.0e-4);
  CHECK(s.relaxation.max_steps == 2'000'000);
  // The relaxation of an all-repulsive packing on request (springs only by default).
  CHECK_FALSE(s.relaxation.repulsive_packing);
  CHECK(parse(edited("max_steps = 2000000", "max_steps = 2000000\nrepulsive_packing = true")).relaxation.repulsive_packing);
  CHECK_THROWS_WITH(parse(edited("max_steps = 2000000", "max_steps = 2000000\nrepulsive_packing = \"yes\"")),
                    Catch::Contains("relaxation.repulsive_packing: expected true or false, found"));
  CHECK(s.oedometer.wall_step_m == 3.0e-11);
  CHECK(s.oedometer.background_damping_kg_s == 4.0e-10);
  CHECK(s.oedometer.max_steps == 3'000'000);
  // A key added after the fixture's line numbers were fixed, so set by an edit.
  CHECK(parse(edited("max_steps = 3000000", "max_steps = 3000000\nfree_wall_steps = 7000")).oedometer.free_wall_steps == 7000);
  CHECK(parse(edited("max_steps = 3000000", "max_steps = 3000000\nfar_coulomb_every_steps = 8"))
            .oedometer.far_coulomb_every_steps == 8);
  // The box shape goes to the gas and to the isotropic compression, which keeps it.
  const CompressionScene tall = parse(edited("gap_m = 0.3e-6", "gap_m = 0.3e-6\nheight_to_width = 2.5"));
  CHECK(tall.specimen.height_to_width == 2.5);
  CHECK(tall.isotropic.height_to_width == 2.5);
  CHECK(s.specimen.height_to_width == 1.0);
  CHECK(s.isotropic.height_to_width == 1.0);
  // Side walls by default; a laterally periodic specimen on request.
  CHECK_FALSE(s.specimen.laterally_periodic);
  CHECK(parse(edited("gap_m = 0.3e-6", "gap_m = 0.3e-6\nlaterally_periodic = true")).specimen.laterally_periodic);
  CHECK_THROWS_WITH(parse(edited("gap_m = 0.3e-6", "gap_m = 0.3e-6\nlaterally_periodic = 1")),
                    Catch::Contains("specimen.laterally_periodic: expected true or false, found"));

  REQUIRE(s.path.size() == 3);
  CHECK(s.path[0].direction == LegDirection::load);
  CHECK(s.path[0].target_stress_pa == 100e3);
  CHECK(s.path[1].direction == LegDirection::unload);
  CHECK(s.path[1].target_stress_pa == 10e3);
  CHECK(s.path[2].direction == LegDirection::load);
  CHECK(s.path[2].target_stress_pa == 300e3);
  CHECK(s.hold_points_pa == std::vector<double>{50e3, 100e3, 200e3});

  CHECK(s.system.threads == 2);
  CHECK(s.system.time_step_fraction == 0.01);
  CHECK(s.system.skin_m == 1.0e-7);
  CHECK(s.record_every_steps == 500);
}

TEST_CASE("a compression scene leaves what it does not name at the stage defaults", "[experiments][compression]") {
  const CompressionScene s = parse(minimal_scene);
  CHECK(s.title == "scene");
  const dem::GasSettings gas;
  CHECK(s.specimen.rod_count == gas.rod_count);
  CHECK(s.specimen.spheres_per_rod == gas.spheres_per_rod);
  CHECK(s.specimen.radius_m == gas.radius_m);
  CHECK(s.specimen.charges == gas.charges);
  CHECK(s.specimen.void_ratio == gas.void_ratio);
  CHECK(s.specimen.gap_m == gas.gap_m);
  CHECK(s.specimen.seed == gas.seed);
  // Table 3.1 values the stages default to, written out so a changed default shows here.
  CHECK(s.isotropic.wall_speed_m_s == dem::IsotropicCompressionSettings{}.wall_speed_m_s);
  CHECK(s.isotropic.interactions_per_rod == 3.0);
  CHECK(s.isotropic.background_damping_kg_s == 0.0); // no drag: it piles the gas up at the walls
  CHECK(s.relaxation.background_damping_kg_s == 3.16e-9);
  CHECK(s.relaxation.kinetic_to_elastic == 1e-5);
  CHECK(s.oedometer.wall_step_m == 1.6e-11);
  CHECK(s.oedometer.background_damping_kg_s == 3.16e-10);
  CHECK(s.oedometer.free_wall_steps == 50'000);
  CHECK(s.oedometer.far_coulomb_every_steps == 1); // every force at every step unless asked
  CHECK(s.parameters.coulomb.stiffness_n_m == 0.0);
  CHECK(s.hold_points_pa.empty());
  CHECK(s.system.threads == 1);
}

TEST_CASE("a compression scene with an unknown key names its file, line and column", "[experiments][compression]") {
  CHECK_THROWS_WITH(parse(edited("wall_speed_m_s = 2.5", "wall_speed = 2.5")),
                    Catch::StartsWith("scene.toml:28:1: isotropic.wall_speed: unknown key (isotropic takes "
                                      "wall_speed_m_s"));
  CHECK_THROWS_WITH(parse(edited("{ unload_to_pa = 10e3 }", "{ unload_pa = 10e3 }")),
                    Catch::StartsWith("scene.toml:42:35: oedometer.path[1].unload_pa: unknown key"));
  CHECK_THROWS_WITH(parse(edited("[run]", "[runs]")), Catch::Contains("scene.toml:45:2: runs: unknown key"));
}

TEST_CASE("a compression path entry that cannot follow the one before is refused at its line", "[experiments][compression]") {
  // Both directions in one entry.
  CHECK_THROWS_WITH(parse(edited("{ unload_to_pa = 10e3 }", "{ unload_to_pa = 10e3, load_to_pa = 5e3 }")),
                    Catch::Contains("scene.toml:42:") && Catch::Contains("exactly one of load_to_pa and unload_to_pa"));
  // An unload that does not go below the previous target, a load that does not go above it.
  CHECK_THROWS_WITH(parse(edited("unload_to_pa = 10e3", "unload_to_pa = 150e3")),
                    Catch::Contains("scene.toml:42:") && Catch::Contains("oedometer.path[1].unload_to_pa: must be "
                                                                         "below the previous target 100000 Pa"));
  CHECK_THROWS_WITH(parse(edited("load_to_pa = 300e3", "load_to_pa = 5e3")),
                    Catch::Contains("path[2].load_to_pa: must be above the previous target 10000 Pa"));
  // The relaxed specimen can only be loaded first.
  CHECK_THROWS_WITH(parse(edited("path = [{ load_to_pa = 100e3 }, ", "path = [")),
                    Catch::Contains("path[0].unload_to_pa: the path starts from the relaxed specimen"));
  CHECK_THROWS_WITH(parse(edited("path = [{", "path = [3.0, {")),
                    Catch::Contains("scene.toml:42:") && Catch::Contains("oedometer.path: expected tables"));
  CHECK_THROWS_WITH(parse(edited("load_to_pa = 100e3", "load_to_pa = -1.0")), Catch::Contains("must be > 0, found -1"));
  // 350 kPa is beyond every load; 200 before 100 does not increase.
  CHECK_THROWS_WITH(parse(edited("[50e3, 100e3, 200e3]", "[50e3, 350e3]")),
                    Catch::Contains("scene.toml:43:") && Catch::Contains("entry 1, 350000 Pa, lies on no loading leg"));
  CHECK_THROWS_WITH(parse(edited("[50e3, 100e3, 200e3]", "[200e3, 100e3]")),
                    Catch::Contains("stresses must increase (entry 1)"));
  CHECK_THROWS_WITH(parse(edited("path = [{ load_to_pa = 100e3 }, { unload_to_pa = 10e3 }, { load_to_pa = 300e3 }]\n",
                                 "")),
                    Catch::Contains("oedometer: path missing (required)"));
}

TEST_CASE("a compression scene refuses values the stages would refuse", "[experiments][compression]") {
  CHECK_THROWS_WITH(parse(edited("rods = 30", "rods = 0")),
                    Catch::Contains("scene.toml:18:8: specimen.rods: must be an integer >= 1, found 0"));
  CHECK_THROWS_WITH(parse(edited("charges = \"all_negative\"", "charges = \"negative\"")),
                    Catch::Contains("specimen.charges: expected \"none\", \"all_negative\" or \"ends_positive\""));
  CHECK_THROWS_WITH(parse(edited("seed = 7", "seed = -7")), Catch::Contains("specimen.seed: must be an integer >= 0"));
  CHECK_THROWS_WITH(parse(edited("gap_m = 0.3e-6", "gap_m = 0.3e-6\nheight_to_width = 0.0")),
                    Catch::Contains("scene.toml:26:19: specimen.height_to_width: must be > 0, found 0"));
  CHECK_THROWS_WITH(parse(edited("bond_rest_overlap_m = 0.4e-6", "bond_rest_overlap_m = 0.0")),
                    Catch::Contains("scene.toml:2:23: bond_rest_overlap_m: rods need bond_rest_overlap_m > 0"));
  // Beyond R the straight-rod area double counts (dem/specimen.hpp).
  CHECK_THROWS_WITH(parse(edited("bond_rest_overlap_m = 0.4e-6", "bond_rest_overlap_m = 0.7e-6")),
                    Catch::StartsWith("scene.toml:1:1: scene:"));
  CHECK_THROWS_WITH(parse(edited("wall_step_m = 3.0e-11", "wall_step_m = 0.0")),
                    Catch::Contains("oedometer.wall_step_m: must be > 0, found 0"));
  CHECK_THROWS_WITH(parse(edited("threads = 2", "threads = 2.0")), Catch::Contains("run.threads: expected an integer"));
  CHECK_THROWS_WITH(parse(edited("max_steps = 3000000", "max_steps = 3000000\nfar_coulomb_every_steps = 0")),
                    Catch::Contains("oedometer.far_coulomb_every_steps: must be") && Catch::Contains("found 0"));
  CHECK_THROWS_WITH(parse(edited("max_steps = 3000000", "max_steps = 3000000\nfar_coulomb_every_steps = 5000")),
                    Catch::Contains("oedometer.far_coulomb_every_steps: must be at most 1000, found 5000"));
}

TEST_CASE("a hold point belongs to the first loading leg that reaches it", "[experiments][compression]") {
  const CompressionScene s = parse(full_scene);
  CHECK(experiments::loading_leg_holding(s.path, 50e3) == 0);
  CHECK(experiments::loading_leg_holding(s.path, 100e3) == 0);  // a leg's own target
  CHECK(experiments::loading_leg_holding(s.path, 200e3) == 2);  // above the first peak: the reload
  CHECK(experiments::loading_leg_holding(s.path, 5e3) == 0);    // the unload stops at 10 kPa, not below
  CHECK(experiments::loading_leg_holding(s.path, 301e3) == 3);  // none
}
