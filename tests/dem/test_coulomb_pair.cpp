#include <catch2/catch.hpp>

#include "dem/dem_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

using namespace dem_test;

// Appendix B two-sphere checks in SI: spheres of R = 1 m and 1 kg, kn = 1e6 N/m (Tables B1, B2),
// Coulombian ramp of stiffness kCoul = F_max / F_range over the gap range F_range.
namespace {

constexpr double radius_m = 1.0;
const double unit_mass_density = 3.0 / (4.0 * std::numbers::pi); // 1 kg spheres

InteractionParameters appendix_b(double coulomb_max_force_n, double range_m) {
  InteractionParameters p;
  p.sphere_contact.normal_stiffness_n_m = 1e6;
  p.coulomb = {coulomb_max_force_n / range_m, range_m};
  return p;
}

SceneState<2> pair_at(const InteractionParameters& p, double overlap_m, double speed_m_s, std::int8_t qa,
                      std::int8_t qb) {
  SceneState<2> s;
  s.parameters = p;
  for (int side : {-1, 1}) {
    SphereSpec<2> sphere;
    sphere.radius_m = radius_m;
    sphere.density_kg_m3 = unit_mass_density;
    sphere.position_m = Vec<2>(side * (radius_m - 0.5 * overlap_m), 0.0);
    sphere.velocity_m_s = Vec<2>(-0.5 * side * speed_m_s, 0.0);
    sphere.charge = side < 0 ? qa : qb;
    s.particles.add(sphere);
  }
  return s;
}

// Normal force on the right sphere (positive pushes the spheres apart) and the elastic energy.
struct Static {
  double force_n;
  double energy_j;
};

Static at_rest(const InteractionParameters& p, double overlap_m, std::int8_t qa, std::int8_t qb) {
  const System<2> system(pair_at(p, overlap_m, 0.0, qa, qb), {});
  return {system.particles().force[1].x(), system.energies().elastic_j()};
}

// With the Coulombian forces as impulses every `far_coulomb_every_steps` steps (1: every step).
double contact_time(const InteractionParameters& p, double gap_m, double speed_m_s, std::int8_t qa,
                    std::int8_t qb, std::uint32_t far_coulomb_every_steps = 1) {
  System<2> system(pair_at(p, -gap_m, speed_m_s, qa, qb), {});
  system.set_far_coulomb_interval(far_coulomb_every_steps);
  double previous = overlap_of_pair(system);
  while (system.time_s() < 10.0) {
    system.step();
    const double overlap = overlap_of_pair(system);
    if (overlap > 0.0) return system.time_s() - system.time_step_s() * overlap / (overlap - previous);
    previous = overlap;
  }
  return -1.0;
}

} // namespace

TEST_CASE("the Appendix B force-overlap law is the ramp and its energy is its integral",
          "[dem][coulomb]") {
  for (double range : {0.5, 1.0, 2.0}) {       // Table B2
    for (double max_force : {10.0, 30.0}) {    // Table B1
      const InteractionParameters p = appendix_b(max_force, range);
      const double k = max_force / range;
      for (auto [qa, qb, sign] : {std::tuple{1, 1, 1.0}, std::tuple{1, -1, -1.0}, std::tuple{-1, -1, 1.0},
                                  std::tuple{0, -1, 0.0}}) {
        const auto a = static_cast<std::int8_t>(qa);
        const auto b = static_cast<std::int8_t>(qb);
        for (double overlap : {-1.2 * range, -0.7 * range, -0.3 * range, 1e-6, 1e-5}) {
          const double expected = 1e6 * std::max(overlap, 0.0) + sign * k * std::clamp(overlap + range, 0.0, range);
          CHECK(at_rest(p, overlap, a, b).force_n == Approx(expected).margin(1e-9 * max_force));
          const double h = 1e-7;
          const double slope = (at_rest(p, overlap + h, a, b).energy_j - at_rest(p, overlap - h, a, b).energy_j) /
                               (2.0 * h);
          CHECK(slope == Approx(expected).epsilon(1e-5).margin(1e-6));
        }
      }
    }
  }
}

// Inside the range the relative motion is harmonic: s'' = -+ (kCoul / m_eff) s for the penetration s
// of the range, so contact comes asin(w r / v)/w (repulsion) or asinh(w r / v)/w (attraction) after
// the spheres enter it, instead of r / v.
TEST_CASE("repulsion slows the approach and attraction speeds it as the ramp predicts",
          "[dem][coulomb]") {
  const double speed = 10.0;
  const double gap = 2.5;
  for (double range : {0.5, 1.0, 2.0}) {
    const InteractionParameters p = appendix_b(10.0 * range, range); // kCoul = 10 N/m, Table B2
    const double w = std::sqrt(10.0 / 0.5);
    const double entering = (gap - range) / speed;
    const double neutral = contact_time(p, gap, speed, 0, 0);
    const double repelled = contact_time(p, gap, speed, 1, 1);
    const double attracted = contact_time(p, gap, speed, 1, -1);
    CHECK(neutral == Approx(gap / speed).epsilon(1e-4));
    CHECK(repelled == Approx(entering + std::asin(w * range / speed) / w).epsilon(1e-3));
    CHECK(attracted == Approx(entering + std::asinh(w * range / speed) / w).epsilon(1e-3));
    CHECK(repelled > neutral);
    CHECK(attracted < neutral);
  }
}

// The pair loop takes Coulomb-only pairs four at a time (dem/src/lanes.hpp): a charged gas in which
// nothing touches must get, sphere by sphere, the force of a plain sum of eq. 3.4 over all pairs.
TEST_CASE("the Coulombian forces of a charged gas are the direct sum over all pairs", "[dem][coulomb]") {
  InteractionParameters p = thesis_table_3_1(0.5, 0.0);
  const SceneState<2> scene = walled_gas(p, 24, 0.0, true);
  System<2> system(scene, {});
  const Particles<2>& q = system.particles();
  const std::size_t n = q.size();
  std::vector<Vec<2>> expected(n, Vec<2>::Zero());
  int in_range = 0;
  int touching = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec<2> d = q.position[i] - q.position[j];
      const double distance = d.norm();
      const double gap = distance - q.radius[i] - q.radius[j];
      touching += gap < 0.0 ? 1 : 0;
      if (!(gap < p.coulomb.range_m)) continue;
      const double product = static_cast<double>(q.charge[i] * q.charge[j]);
      in_range += product != 0.0 ? 1 : 0;
      const double magnitude = product * p.coulomb.stiffness_n_m * std::clamp(p.coulomb.range_m - gap, 0.0, p.coulomb.range_m);
      expected[i] += magnitude / distance * d;
      expected[j] -= magnitude / distance * d;
    }
  }
  REQUIRE(touching == 0);
  REQUIRE(in_range > 100); // many Coulomb-only pairs: whole blocks of four and remainders
  double largest = 0.0;
  for (const Vec<2>& f : expected) largest = std::max(largest, f.norm());
  int off = 0;
  for (std::size_t i = 0; i < n; ++i) off += (q.force[i] - expected[i]).norm() <= 1e-12 * largest ? 0 : 1;
  CHECK(off == 0);
  CHECK(largest > 0.1 * p.coulomb.stiffness_n_m * p.coulomb.range_m);
}

// Impulse multiple time stepping (System::set_far_coulomb_interval): the Coulombian force of a pair
// that does not touch comes every N steps as N times the force. The ramp is soft next to the
// contact (kCoul = 10 N/m against kn = 1e6 N/m), so the contact times stay those of the ramp.
TEST_CASE("Coulombian impulses every N steps keep the ramp's contact times", "[dem][coulomb]") {
  const double speed = 10.0;
  const double gap = 2.5;
  const double range = 1.0;
  const InteractionParameters p = appendix_b(10.0 * range, range);
  const double w = std::sqrt(10.0 / 0.5);
  const double entering = (gap - range) / speed;
  for (std::uint32_t steps : {8u, 50u}) {
    const double repelled = contact_time(p, gap, speed, 1, 1, steps);
    const double attracted = contact_time(p, gap, speed, 1, -1, steps);
    CHECK(repelled == Approx(entering + std::asin(w * range / speed) / w).epsilon(1e-3));
    CHECK(attracted == Approx(entering + std::asinh(w * range / speed) / w).epsilon(1e-3));
    // The impulses are in effect: another integration than one force per step.
    CHECK(repelled != contact_time(p, gap, speed, 1, 1));
    CHECK(attracted != contact_time(p, gap, speed, 1, -1));
  }
}

TEST_CASE("the Coulombian impulse interval is refused at 0 and beyond a tenth of the ramp's collision time",
          "[dem][coulomb]") {
  System<2> system(pair_at(appendix_b(10.0, 1.0), -2.5, 0.0, 1, -1), {});
  const TimeStepChoice& choice = system.time_step();
  const auto ramp = std::find_if(choice.interactions.begin(), choice.interactions.end(),
                                 [](const InteractionStiffness& e) { return e.name == "Coulombian ramp"; });
  REQUIRE(ramp != choice.interactions.end());
  const auto most = static_cast<std::uint32_t>(0.1 * ramp->collision_time_s / system.time_step_s());
  REQUIRE(most > 100);
  CHECK_THROWS_WITH(system.set_far_coulomb_interval(0), Catch::Contains("at least 1 step"));
  CHECK_THROWS_WITH(system.set_far_coulomb_interval(most + 1),
                    Catch::Contains("collision time of the Coulombian ramp") &&
                        Catch::Contains("at most " + std::to_string(most) + " steps"));
  CHECK(system.far_coulomb_interval() == 1); // refused: nothing changed
  system.set_far_coulomb_interval(most);
  CHECK(system.far_coulomb_interval() == most);
}
