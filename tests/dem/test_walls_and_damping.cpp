#include <catch2/catch.hpp>

#include "benderlab/dem/measurements.hpp"
#include "dem/dem_scenes.hpp"

#include <cmath>

using namespace dem_test;

namespace {

SceneState<2> sphere_on_floor(double overlap_m) {
  SceneState<2> s;
  s.parameters = table_3_1_normal_only();
  s.walls = {{"floor", Vec<2>(0.0, 1.0), 0.0, {}, Vec<2>::Zero()}};
  SphereSpec<2> sphere;
  sphere.radius_m = table_radius_m;
  sphere.density_kg_m3 = table_density;
  sphere.position_m = Vec<2>(0.0, table_radius_m - overlap_m);
  s.particles.add(sphere);
  return s;
}

} // namespace

TEST_CASE("a wall reports the force the spheres exert on it", "[dem][walls]") {
  const double overlap = 1e-9;
  const System<2> system(sphere_on_floor(overlap), {});
  const Vec<2> on_wall = system.walls()[0].force_n;
  CHECK(on_wall.x() == Approx(0.0).margin(1e-20));
  CHECK(on_wall.y() == Approx(-1e3 * overlap).epsilon(1e-12)); // pushed down by kn delta
  CHECK(system.particles().force[0].y() == Approx(1e3 * overlap).epsilon(1e-12));
}

TEST_CASE("walls follow a constant velocity or a table of offsets", "[dem][walls]") {
  SceneState<2> s = sphere_on_floor(-1e-6); // the sphere floats 1 um above the floor
  s.walls[0].motion.velocity_m_s = 0.01;
  Wall<2> lid{"lid", Vec<2>(0.0, -1.0), -10e-6, {}, Vec<2>::Zero()};
  lid.motion.times_s = {0.0, 1e-8, 2e-8};
  lid.motion.offsets_m = {-10e-6, -9e-6, -9.5e-6}; // down by 1 um, then back up by 0.5 um
  s.walls.push_back(lid);
  System<2> system(s, {});
  const double dt = system.time_step_s();
  const auto steps = static_cast<std::uint64_t>(std::lround(1.5e-8 / dt));
  system.run(steps);
  const double t = system.time_s();
  CHECK(system.walls()[0].offset_m == Approx(0.01 * t).epsilon(1e-9));
  CHECK(system.walls()[1].offset_m == Approx(-9e-6 - 0.5e-6 * (t - 1e-8) / 1e-8).epsilon(1e-9));
  CHECK(system.walls()[1].velocity_at(t) == Approx(-0.5e-6 / 1e-8).epsilon(1e-12));
  CHECK(system.walls()[1].velocity_at(3e-8) == 0.0);
}

TEST_CASE("a wall table with times that do not increase is refused", "[dem][walls]") {
  SceneState<2> s = sphere_on_floor(0.0);
  s.walls[0].motion.times_s = {0.0, 0.0};
  s.walls[0].motion.offsets_m = {0.0, 1e-6};
  CHECK_THROWS_WITH(System<2>(s, {}), Catch::Contains("floor") && Catch::Contains("increase"));
}

TEST_CASE("background damping slows a free sphere as exp(-Gamma t / m)", "[dem][damping]") {
  InteractionParameters p = table_3_1_normal_only();
  p.background_damping_kg_s = 3.16e-9; // Table 3.1, relaxation
  SceneState<3> s = head_on_pair<3>(p, 10.0 * table_radius_m, 0.0);
  s.particles.velocity[0] = Vec<3>(1.0, 0.0, 0.0);
  s.particles.velocity[1] = Vec<3>(-1.0, 0.0, 0.0);
  s.particles.position[0].x() -= 100.0 * table_radius_m; // far apart: no contact during the run
  s.particles.position[1].x() += 100.0 * table_radius_m;
  System<3> system(s, {});
  system.run(20000);
  const double m = system.particles().mass[0];
  const double expected = std::exp(-3.16e-9 * system.time_s() / m);
  // The drag uses the half-step velocity, which lags by dt/2: a relative error of about
  // (Gamma dt / m)(Gamma t / m) / 2 = 1.4e-4 here.
  CHECK(system.particles().velocity[0].x() == Approx(expected).epsilon(3e-4));
  CHECK(expected < 0.6); // the run saw real decay
}

TEST_CASE("the stress on a wall is its normal force over the loaded area", "[dem][walls]") {
  const double overlap = 2e-9;
  const System<2> system(sphere_on_floor(overlap), {});
  // kn delta = 2e-6 N over 10 um x 1 um.
  CHECK(wall_normal_stress(system, 0, 10e-6, 1e-6) == Approx(1e3 * overlap / 1e-11).epsilon(1e-12));
  CHECK_THROWS_AS(wall_normal_stress(system, 0, 0.0, 1e-6), std::invalid_argument);
}

TEST_CASE("a stage can change the background damping between runs", "[dem][damping]") {
  System<2> system(sphere_on_floor(-1e-6), {});
  system.set_background_damping(3.16e-10);
  CHECK(system.parameters().background_damping_kg_s == 3.16e-10);
  CHECK_THROWS_WITH(system.set_background_damping(-1.0), Catch::Contains("background damping"));
  CHECK(system.parameters().background_damping_kg_s == 3.16e-10);
}
