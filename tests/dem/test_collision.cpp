#include <catch2/catch.hpp>

#include "benderlab/dem/collision.hpp"

using namespace benderlab::dem;

// Thesis Table 3.1: R = 0.5 um, density 2605 kg/m3, kn = 1e3 N/m, gamma_n = 5.7e-8 kg/s give a
// collision time of 2.6e-9 s and a restitution coefficient of 0.9 (both printed to 2 digits).
TEST_CASE("collision time and restitution of thesis Table 3.1", "[collision]") {
  const double m = sphere_mass(0.5e-6, 2605.0);
  const Collision c = linear_collision(1e3, 5.7e-8, reduced_mass(m, m));
  CHECK(c.duration_s == Approx(2.6e-9).epsilon(0.01));
  CHECK(c.restitution == Approx(0.9).epsilon(0.005));
}

TEST_CASE("spring and dashpot from a target collision round-trip", "[collision]") {
  const double m_eff = 3.2e-16;
  const SpringDashpot sd = spring_dashpot_for({4e-9, 0.75}, m_eff);
  const Collision back = linear_collision(sd.stiffness_n_m, sd.damping_kg_s, m_eff);
  CHECK(back.duration_s == Approx(4e-9).epsilon(1e-12));
  CHECK(back.restitution == Approx(0.75).epsilon(1e-12));
}

TEST_CASE("an over-damped contact is refused with its numbers", "[collision]") {
  CHECK_THROWS_WITH(linear_collision(1.0, 10.0, 1.0), Catch::Contains("gamma = 10"));
}
