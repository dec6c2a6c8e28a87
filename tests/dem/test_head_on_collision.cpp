#include <catch2/catch.hpp>

#include "dem/dem_scenes.hpp"

using namespace dem_test;

namespace {

struct MeasuredCollision {
  double duration_s;
  double restitution;
};

// Runs two spheres into each other and times the contact from the first to the last step with
// overlap, interpolating the crossings of zero overlap linearly between steps.
template <int D> MeasuredCollision collide(const InteractionParameters& p, double speed_m_s) {
  System<D> system(head_on_pair<D>(p, 0.01 * table_radius_m, speed_m_s), {});
  double previous_overlap = overlap_of_pair(system);
  double start = -1.0;
  for (int k = 0; k < 1'000'000; ++k) {
    system.step();
    const double overlap = overlap_of_pair(system);
    const double fraction = previous_overlap / (previous_overlap - overlap);
    const double crossing = system.time_s() - system.time_step_s() * (1.0 - fraction);
    if (previous_overlap <= 0.0 && overlap > 0.0) start = crossing;
    if (start >= 0.0 && previous_overlap > 0.0 && overlap <= 0.0) {
      const auto& v = system.particles().velocity;
      return {crossing - start, (v[1][0] - v[0][0]) / speed_m_s};
    }
    previous_overlap = overlap;
  }
  FAIL("no collision happened");
  return {};
}

} // namespace

TEST_CASE("head-on collision of Table 3.1 spheres lasts tc and rebounds with e", "[dem][collision]") {
  const InteractionParameters p = table_3_1_normal_only();
  const double m = sphere_mass(table_radius_m, table_density);
  const Collision theory = linear_collision(1e3, 5.7e-8, reduced_mass(m, m));
  for (double speed : {1e-3, 0.1}) {
    const MeasuredCollision in_plane = collide<2>(p, speed);
    const MeasuredCollision in_space = collide<3>(p, speed);
    CHECK(in_plane.duration_s == Approx(theory.duration_s).epsilon(0.005));
    CHECK(in_plane.restitution == Approx(theory.restitution).epsilon(0.005));
    CHECK(in_space.duration_s == Approx(theory.duration_s).epsilon(0.005));
    CHECK(in_space.restitution == Approx(theory.restitution).epsilon(0.005));
  }
  CHECK(theory.duration_s == Approx(2.6e-9).epsilon(0.01));
}

TEST_CASE("the default time step is 0.02 of the Table 3.1 collision time", "[dem][time step]") {
  const System<2> system(head_on_pair<2>(table_3_1_normal_only(), table_radius_m, 0.0), {});
  const double m = sphere_mass(table_radius_m, table_density);
  const Collision theory = linear_collision(1e3, 5.7e-8, reduced_mass(m, m));
  CHECK(system.time_step_s() == Approx(0.02 * theory.duration_s).epsilon(1e-12));
  CHECK(system.time_step().interactions[system.time_step().stiffest].name == "sphere-sphere normal contact");
}
