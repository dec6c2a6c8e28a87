#include <catch2/catch.hpp>

#include "benderlab/dem/rods.hpp"
#include "benderlab/dem/run_errors.hpp"
#include "dem/dem_scenes.hpp"

#include <cmath>
#include <limits>
#include <numbers>

using namespace dem_test;

TEST_CASE("a requested unstable time step is refused with its numbers", "[dem][time step]") {
  SystemSettings settings;
  settings.time_step_s = 2e-9; // tc of Table 3.1 spheres is 2.6e-9 s; the limit (2/omega)(sqrt(1+z^2)-z) is 1.59e-9 s
  try {
    System<2> system(head_on_pair<2>(table_3_1_normal_only(), table_radius_m, 0.0), settings);
    FAIL("accepted an unstable step");
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    CHECK_THAT(message, Catch::Contains("unstable") && Catch::Contains("sphere-sphere normal contact") &&
                            Catch::Contains("1000 N/m") && Catch::Contains("allows at most 1.59"));
  }
  settings.time_step_s = 1.5e-9;
  CHECK_NOTHROW(System<2>(head_on_pair<2>(table_3_1_normal_only(), table_radius_m, 0.0), settings));
}

TEST_CASE("an over-damped contact makes the default step unstable and is refused with its numbers",
          "[dem][time step]") {
  // zeta = gamma / (2 m omega): with gamma 1e-3 kg/s on Table 3.1 spheres zeta is about 1.2e3, so
  // the limit (2/omega)(sqrt(1+zeta^2)-zeta) ~ 1/(omega zeta) is ~4e-13 s, below the default 0.02 tc.
  InteractionParameters p = table_3_1_normal_only();
  p.sphere_contact.normal_damping_kg_s = 1e-3;
  const double m = sphere_mass(table_radius_m, table_density) / 2.0;
  const double omega = std::sqrt(1e3 / m);
  const double zeta = 1e-3 / (2.0 * m * omega);
  const double limit = 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta);
  REQUIRE(0.02 * std::numbers::pi / omega > limit);
  try {
    System<2> system(head_on_pair<2>(p, table_radius_m, 0.0), {});
    FAIL("accepted an over-damped default step");
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    CHECK_THAT(message, Catch::Contains("the default") && Catch::Contains("unstable") &&
                            Catch::Contains("sphere-sphere normal contact") && Catch::Contains("damping ratio"));
  }
  SystemSettings below;
  below.time_step_s = 0.9 * limit;
  CHECK_NOTHROW(System<2>(head_on_pair<2>(p, table_radius_m, 0.0), below));
  SystemSettings above;
  above.time_step_s = 1.1 * limit;
  CHECK_THROWS_AS(System<2>(head_on_pair<2>(p, table_radius_m, 0.0), above), std::invalid_argument);
}

TEST_CASE("the stiffest interaction sets the step: rotation beats a soft normal spring", "[dem][time step]") {
  InteractionParameters p = table_3_1_normal_only();
  p.sphere_contact.tangential_stiffness_n_m = 2e3; // 7 kt / m exceeds 2 kn / m
  const System<2> system(head_on_pair<2>(p, table_radius_m, 0.0), {});
  const auto& choice = system.time_step();
  CHECK(choice.interactions[choice.stiffest].name == "sphere-sphere tangential spring");
  const double m = sphere_mass(table_radius_m, table_density);
  CHECK(choice.interactions[choice.stiffest].angular_frequency_rad_s == Approx(std::sqrt(7.0 * 2e3 / m)));
}

TEST_CASE("a non-finite state stops the run naming the step and the sphere", "[dem][stability]") {
  for (int threads : {1, 2}) {
    SystemSettings settings;
    settings.threads = threads;
    System<2> system(walled_gas(table_3_1_normal_only(), 4, 1.0, false), settings);
    system.run(10);
    system.mutable_particles().velocity[5].x() = std::numeric_limits<double>::quiet_NaN();
    system.mutable_particles().velocity[9].y() = std::numeric_limits<double>::quiet_NaN();
    try {
      system.step();
      FAIL("a NaN velocity went unnoticed");
    } catch (const InstabilityError& e) {
      CHECK(e.sphere() == 5); // the lowest index, whichever thread saw it
      CHECK(e.step() == 10);
      CHECK_THAT(std::string(e.what()), Catch::Contains("sphere 5") && Catch::Contains("non-finite"));
    }
  }
}

TEST_CASE("a sphere that jumps further than half the skin in one step stops the run", "[dem][stability]") {
  System<2> system(walled_gas(table_3_1_normal_only(), 4, 1.0, false), {});
  system.mutable_particles().velocity[2].y() = 1e5;
  CHECK_THROWS_AS(system.step(), InstabilityError);
}

TEST_CASE("a bond torn apart stops the run instead of breaking the rod silently", "[dem][stability]") {
  SceneState<2> s;
  s.parameters = thesis_table_3_1(0.0, 0.0);
  RodSpec<2> rod;
  rod.sphere_count = 2;
  add_rod(rod, s.particles, s.bonds);
  s.particles.velocity[0].x() = -1000.0;
  s.particles.velocity[1].x() = 1000.0;
  SystemSettings settings;
  settings.skin_m = 2e-6;
  System<2> system(s, settings);
  CHECK_THROWS_WITH(system.run(1000), Catch::Contains("bond 0") && Catch::Contains("separated"));
}

TEST_CASE("a bond torn inside a rod's chain is named, though its rod's bonds go four at a time", "[dem][stability]") {
  SceneState<2> s;
  s.parameters = thesis_table_3_1(0.0, 0.0);
  add_rod(RodSpec<2>{}, s.particles, s.bonds);
  // Spheres 0-6 one way, 7-18 the other: only bond 6 (sphere 6 to 7) is stretched.
  for (std::size_t k = 0; k < s.particles.size(); ++k) s.particles.velocity[k].x() = k <= 6 ? -1000.0 : 1000.0;
  SystemSettings settings;
  settings.skin_m = 2e-6;
  System<2> system(s, settings);
  CHECK_THROWS_WITH(system.run(1000), Catch::Contains("bond 6 between spheres 6 and 7") && Catch::Contains("separated"));
}

TEST_CASE("a scene runs only the contact-law parts it uses", "[dem][features]") {
  const System<2> plain(head_on_pair<2>(table_3_1_normal_only(), table_radius_m, 0.0), {});
  CHECK(plain.sphere_features() == ContactFeatures{false, false, false});
  InteractionParameters p = thesis_table_3_1(0.5, 0.0);
  const System<2> uncharged(head_on_pair<2>(p, table_radius_m, 0.0), {});
  CHECK(uncharged.sphere_features().describe() == "normal + tangential + rolling");
  const System<2> charged(head_on_pair<2>(p, table_radius_m, 0.0, -1, 1), {});
  CHECK(charged.sphere_features().describe() == "normal + tangential + rolling + charges");
  p.coulomb.stiffness_n_m = 0.0;
  CHECK_FALSE(System<2>(head_on_pair<2>(p, table_radius_m, 0.0, -1, 1), {}).sphere_features().charges);
}

TEST_CASE("a thread count beyond the machine's processors is refused before the run", "[dem][threads]") {
  SystemSettings settings;
  settings.threads = 100000;
  CHECK_THROWS_WITH(System<2>(head_on_pair<2>(table_3_1_normal_only(), table_radius_m, 0.0), settings),
                    Catch::Contains("threads = 100000 exceeds"));
  settings.threads = 1;
  CHECK_NOTHROW(System<2>(head_on_pair<2>(table_3_1_normal_only(), table_radius_m, 0.0), settings));
}

TEST_CASE("runs are deterministic for a thread count and agree across thread counts", "[dem][threads]") {
  const auto run = [](int threads) {
    SystemSettings settings;
    settings.threads = threads;
    InteractionParameters p = thesis_table_3_1(40.0, 0.0);
    System<2> system(walled_gas(p, 12, 3.0, true), settings);
    system.run(3000);
    return system.particles().position;
  };
  const auto one = run(1);
  const auto two = run(2);
  CHECK(two == run(2));
  double worst = 0.0;
  for (std::size_t k = 0; k < one.size(); ++k) worst = std::max(worst, (one[k] - two[k]).norm());
  CHECK(worst < 1e-6 * table_radius_m);
}
