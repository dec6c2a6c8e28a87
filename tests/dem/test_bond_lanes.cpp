// The bond loop takes a rod's chain of bonds four at a time (dem/src/lanes.hpp) and must give the
// forces of one bond at a time, bit for bit. Listing the same bonds in reverse order breaks every
// chain into runs of one, which the loop takes one by one; on rods that touch nothing else each
// sphere's force is the sum of its two bond shares only, which is the same sum in either order. So
// the two runs must stay identical, capped springs, bent rods, periodic images and threads included.
#include <catch2/catch.hpp>

#include "benderlab/dem/rods.hpp"
#include "dem/dem_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

using namespace dem_test;

namespace {

// Rods of 19 spheres far apart (no contacts, no Coulombian pairs), their spheres shaken: random
// velocities and fast random spins, so that bonds bend and stretch and some springs reach their
// cap. Low friction coefficients bring the caps within a few hundred steps.
SceneState<2> shaken_rods(int rods, bool periodic) {
  SceneState<2> s;
  s.parameters = thesis_table_3_1(0.5, 0.0);
  s.parameters.sphere_contact.friction_coefficient = 0.001;
  s.parameters.sphere_contact.rolling_friction_coefficient = 0.001;
  for (int r = 0; r < rods; ++r) {
    RodSpec<2> rod;
    rod.centre_m = Vec<2>(6e-6 + 14e-6 * (r % 8), 3e-6 + 5e-6 * (r / 8));
    rod.charges = RodCharges::ends_positive;
    add_rod(rod, s.particles, s.bonds);
  }
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::size_t k = 0; k < s.particles.size(); ++k) {
    s.particles.velocity[k] = 0.05 * Vec<2>(unit(random), unit(random));
    s.particles.angular_velocity[k] = 1e7 * unit(random);
  }
  if (periodic) {
    // The first column of rods straddles the periodic x boundary: its bonds see minimum images.
    s.box.periodic = {true, false};
    s.box.lower_m = Vec<2>(6e-6, -1e-3);
    s.box.upper_m = Vec<2>(6e-6 + 14e-6 * 8, 1e-3);
  }
  return s;
}

SceneState<2> with_bonds_reversed(SceneState<2> s) {
  std::reverse(s.bonds.begin(), s.bonds.end());
  return s;
}

bool same_bits(const Vec<2>& a, const Vec<2>& b) { return std::memcmp(a.data(), b.data(), sizeof(Vec<2>)) == 0; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// Bonds whose rolling spring holds less than half its cap mu_r kn overlap.
int rolling_springs_below_half_cap(const System<2>& system) {
  const SceneState<2> s = system.state();
  const ContactParameters& c = s.parameters.sphere_contact;
  int below = 0;
  for (std::size_t b = 0; b < s.bonds.size(); ++b) {
    const Vec<2> d =
        minimum_image(s.box, Vec<2>(s.particles.position[s.bonds[b].first] - s.particles.position[s.bonds[b].second]));
    const double cap = c.rolling_friction_coefficient * c.normal_stiffness_n_m * (2.0 * 0.5e-6 - d.norm());
    below += c.rolling_stiffness_n_m * s.bond_rolling_spring_m[b].norm() < 0.5 * cap ? 1 : 0;
  }
  return below;
}

void check_identical_runs(int rods, bool periodic, int threads) {
  const std::uint64_t steps = 600;
  SystemSettings settings;
  settings.threads = threads;
  System<2> chains(shaken_rods(rods, periodic), settings);
  System<2> singles(with_bonds_reversed(shaken_rods(rods, periodic)), settings);
  chains.run(steps);
  singles.run(steps);
  const auto& a = chains.particles();
  const auto& b = singles.particles();
  int differing = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const bool same = same_bits(a.position[k], b.position[k]) && same_bits(a.velocity[k], b.velocity[k]) &&
                      same_bits(a.force[k], b.force[k]) && same_bits(a.angular_velocity[k], b.angular_velocity[k]) &&
                      same_bits(a.torque[k], b.torque[k]);
    differing += same ? 0 : 1;
  }
  CHECK(differing == 0);
  const SceneState<2> sa = chains.state();
  const SceneState<2> sb = singles.state();
  const std::size_t n = sa.bonds.size();
  int springs_differing = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const bool same = same_bits(sa.bond_tangential_spring_m[k], sb.bond_tangential_spring_m[n - 1 - k]) &&
                      same_bits(sa.bond_rolling_spring_m[k], sb.bond_rolling_spring_m[n - 1 - k]);
    springs_differing += same ? 0 : 1;
  }
  CHECK(springs_differing == 0);
  // The premise: both branches of the capped spring ran. Without caps (friction coefficients of
  // 100) the run would be another one; and at the end many springs are far below their cap.
  SceneState<2> uncapped_scene = shaken_rods(rods, periodic);
  uncapped_scene.parameters.sphere_contact.friction_coefficient = 100.0;
  uncapped_scene.parameters.sphere_contact.rolling_friction_coefficient = 100.0;
  System<2> uncapped(uncapped_scene, settings);
  uncapped.run(steps);
  const SceneState<2> su = uncapped.state();
  int changed_by_caps = 0;
  for (std::size_t k = 0; k < n; ++k) changed_by_caps += same_bits(sa.bond_rolling_spring_m[k], su.bond_rolling_spring_m[k]) ? 0 : 1;
  CHECK(changed_by_caps > 20);
  CHECK(rolling_springs_below_half_cap(chains) > 20);
}

} // namespace

TEST_CASE("bonds four at a time give the forces of one bond at a time, bit for bit", "[dem][rod][bonds]") {
  SECTION("walled box, one thread") { check_identical_runs(6, false, 1); }
  SECTION("periodic images across the boundary") { check_identical_runs(6, true, 1); }
  // 16 rods = 304 spheres: one rod straddles the 256-sphere blocks that two threads share out.
  SECTION("two threads") { check_identical_runs(16, false, 2); }
}
