#include <catch2/catch.hpp>

#include "benderlab/dem/rods.hpp"
#include "dem/dem_scenes.hpp"

#include <cmath>

using namespace dem_test;

namespace {

SceneState<2> spinning_rod(double spin_rad_s, const Vec<2>& velocity_m_s) {
  SceneState<2> s;
  s.parameters = thesis_table_3_1(0.5, 0.0);
  RodSpec<2> rod;
  rod.axis = Vec<2>(1.0, 0.0);
  rod.charges = RodCharges::ends_positive;
  add_rod(rod, s.particles, s.bonds);
  // Rigid motion: v_k = v + omega x r_k, and every sphere turns with the rod.
  for (std::size_t k = 0; k < s.particles.size(); ++k) {
    s.particles.velocity[k] = velocity_m_s + cross(spin_rad_s, s.particles.position[k]);
    s.particles.angular_velocity[k] = spin_rad_s;
  }
  return s;
}

double bond_overlap(const Particles<2>& p, const Bond& b) {
  return p.radius[b.first] + p.radius[b.second] - (p.position[b.first] - p.position[b.second]).norm();
}

} // namespace

TEST_CASE("a rod of 19 bonded spheres is 20 R long and rests at the bond overlap", "[dem][rod]") {
  System<2> system(spinning_rod(0.0, Vec<2>::Zero()), {});
  const auto& p = system.particles();
  REQUIRE(p.size() == 19);
  REQUIRE(system.bonds().size() == 18);
  CHECK((p.position[18] - p.position[0]).norm() + 2.0 * p.radius[0] == Approx(20.0 * 0.5e-6).epsilon(1e-12));
  system.run(5000);
  for (const Bond& b : system.bonds()) CHECK(bond_overlap(p, b) == Approx(0.5e-6).epsilon(1e-9));
  CHECK(system.energies().total_j() == Approx(0.0).margin(1e-30));
  // The charged ends do not act on their own rod.
  CHECK(system.sphere_features().charges);
  CHECK(p.force[0].norm() < 1e-18);
}

TEST_CASE("a free rod moves and turns as one body", "[dem][rod]") {
  const double spin = 1e5; // rad/s: the tips move at 0.45 m/s, 0.1 rad in 1 us
  const Vec<2> velocity(0.3, -0.2);
  System<2> system(spinning_rod(spin, velocity), {});
  const auto& p = system.particles();
  const auto steps = static_cast<std::uint64_t>(std::lround(1e-6 / system.time_step_s()));
  system.run(steps);
  const double t = system.time_s();
  Vec<2> centre = Vec<2>::Zero();
  Vec<2> momentum = Vec<2>::Zero();
  for (std::size_t k = 0; k < p.size(); ++k) {
    centre += p.position[k] / 19.0;
    momentum += p.mass[k] * p.velocity[k];
  }
  CHECK((centre - velocity * t).norm() < 1e-9 * 0.5e-6);
  CHECK((momentum / (19.0 * p.mass[0]) - velocity).norm() < 1e-12);
  // Turning about y by +omega t moves the axis (1, 0) to (cos, -sin) in (x, z).
  const Vec<2> axis = (p.position[18] - p.position[0]).normalized();
  CHECK(std::atan2(-axis.y(), axis.x()) == Approx(spin * t).epsilon(1e-3));
  CHECK((p.position[18] - p.position[0]).norm() == Approx(18.0 * 0.5e-6).epsilon(1e-6));
  for (std::size_t k = 0; k < p.size(); ++k) CHECK(p.angular_velocity[k] == Approx(spin).epsilon(1e-3));
}

TEST_CASE("rods refuse impossible shapes", "[dem][rod]") {
  Particles<3> p;
  std::vector<Bond> bonds;
  RodSpec<3> rod;
  rod.overlap_m = 2.0 * rod.radius_m;
  CHECK_THROWS_WITH(add_rod(rod, p, bonds), Catch::Contains("overlap"));
  rod.overlap_m = 0.5e-6;
  rod.axis = Vec<3>(1.0, 1.0, 0.0);
  CHECK_THROWS_WITH(add_rod(rod, p, bonds), Catch::Contains("unit"));
  CHECK(p.size() == 0);
}
