// Contact counts on hand-built layouts whose counts follow from the geometry (worked out below).
#include <catch2/catch.hpp>

#include "benderlab/dem/measurements.hpp"
#include "benderlab/dem/rods.hpp"

#include <algorithm>
#include <vector>

using namespace benderlab::dem;

namespace {

constexpr double radius_m = 0.5e-6;
constexpr double water_ph4_coulomb_n_m = 0.5; // Table 3.2
constexpr double relaxation_damping_kg_s = 3.16e-9;

SceneState<2> two_rods(const RodSpec<2>& a, const RodSpec<2>& b) {
  SceneState<2> s;
  s.parameters = thesis_table_3_1(water_ph4_coulomb_n_m, relaxation_damping_kg_s);
  add_rod(a, s.particles, s.bonds);
  add_rod(b, s.particles, s.bonds);
  return s;
}

} // namespace

TEST_CASE("a pH 4 rod standing on the face of another makes one edge-to-face contact",
          "[dem][measurements][coordination]") {
  // Rod A along x, spheres at x = j R (j = -9..9), z = 0. Rod B along z above its middle, the
  // positive end sphere at z = 1.9 R (overlap 0.1 R with A's sphere j = 0), then z = 2.9 R, ...
  RodSpec<2> a;
  a.charges = RodCharges::ends_positive;
  RodSpec<2> b = a;
  b.axis = Vec<2>::UnitY();
  b.centre_m = Vec<2>(0.0, 1.9 * radius_m + 9.0 * radius_m);
  const System<2> system(two_rods(a, b), {});
  const Coordination c = coordination(system);
  CHECK(c.mechanical_contacts == 1);
  CHECK(c.edge_to_face_contacts == 1);
  // Within delta* = R of a surface (centres closer than 3 R): B's end sphere with A's j = +-1, +-2
  // (distance^2 = j^2 + 1.9^2 < 9), all negative; B's second sphere (z = 2.9 R) with j = 0.
  CHECK(c.long_range_interactions == 5);
  CHECK(c.edge_to_face_interactions == 4);
  CHECK(c.rods == 2);
  CHECK(c.rod_mechanical_contacts == 1);
  CHECK(c.rod_long_range_interactions == 0);
  CHECK(c.mechanical_per_rod == 1.0);
  CHECK(c.long_range_per_rod == 0.0);
  CHECK(c.force_carrying_rods == 2);
  // Both rods carry force, through their one contact: all their spheres are loaded.
  const std::vector<bool> loaded = force_carrying_spheres(system);
  CHECK(std::count(loaded.begin(), loaded.end(), true) == 38);
}

TEST_CASE("parallel rods within the Coulomb range but apart interact at long range only",
          "[dem][measurements][coordination]") {
  // B lies 2.5 R above A (gap 0.5 R < delta*): sphere pairs |j - k| <= 1 (1 + 2.5^2 < 9), i.e.
  // 19 + 2 x 18 = 55 pairs; edge-to-face: each positive end with the negative neighbour of the
  // other rod's end, 4 pairs.
  RodSpec<2> a;
  a.charges = RodCharges::ends_positive;
  RodSpec<2> b = a;
  b.centre_m = Vec<2>(0.0, 2.5 * radius_m);
  const Coordination c = coordination(System<2>(two_rods(a, b), {}));
  CHECK(c.mechanical_contacts == 0);
  CHECK(c.long_range_interactions == 55);
  CHECK(c.edge_to_face_interactions == 4);
  CHECK(c.rod_mechanical_contacts == 0);
  CHECK(c.rod_long_range_interactions == 1);
  CHECK(c.long_range_per_rod == 1.0);
  // Held at long range only: neither rod carries mechanical force.
  CHECK(c.force_carrying_rods == 0);
  const std::vector<bool> loaded = force_carrying_spheres(System<2>(two_rods(a, b), {}));
  CHECK(std::count(loaded.begin(), loaded.end(), true) == 0);

  // Uncharged rods feel nothing at a distance.
  a.charges = RodCharges::none;
  b.charges = RodCharges::none;
  const Coordination neutral = coordination(System<2>(two_rods(a, b), {}));
  CHECK(neutral.long_range_interactions == 0);
  CHECK(neutral.rod_long_range_interactions == 0);
}

TEST_CASE("spheres without a rod count as rods of one", "[dem][measurements][coordination]") {
  SceneState<3> s;
  s.parameters = thesis_table_3_1(0.0, 0.0);
  for (const double x : {0.0, 1.9 * radius_m, 10.0 * radius_m}) {
    SphereSpec<3> sphere;
    sphere.position_m = Vec<3>(x, 0.0, 0.0);
    sphere.radius_m = radius_m;
    sphere.density_kg_m3 = 2605.0;
    s.particles.add(sphere);
  }
  const Coordination c = coordination(System<3>(s, {}));
  CHECK(c.rods == 3);
  CHECK(c.mechanical_contacts == 1);
  CHECK(c.rod_mechanical_contacts == 1);
  CHECK(c.mechanical_per_rod == Approx(2.0 / 3.0).epsilon(1e-15));
  CHECK(c.force_carrying_rods == 2);
  // The two touching spheres carry force, the one far away does not.
  CHECK(force_carrying_spheres(System<3>(s, {})) == std::vector<bool>{true, true, false});
}

TEST_CASE("interactions are placed in the middle of the overlap or of the gap", "[dem][measurements][coordination]") {
  SceneState<2> s;
  s.parameters = thesis_table_3_1(0.5, 0.0);
  const double r = 0.5e-6;
  // Spheres 0-1 overlap by 0.2 R around x = 0; sphere 2 sits 0.4 R beyond sphere 1 (inside delta* = R).
  for (auto [x, q] : {std::pair{-0.9 * r, -1}, std::pair{0.9 * r, 1}, std::pair{0.9 * r + 2.4 * r, -1}}) {
    SphereSpec<2> sphere;
    sphere.position_m = Vec<2>(x, 0.0);
    sphere.radius_m = r;
    sphere.density_kg_m3 = 2605.0;
    sphere.charge = static_cast<std::int8_t>(q);
    s.particles.add(sphere);
  }
  const System<2> system(s, {});
  const auto found = interactions(system);
  REQUIRE(found.size() == 2);
  CHECK(found[0].kind == InteractionKind::mechanical);
  CHECK(found[0].edge_to_face);
  CHECK(found[0].point_m.x() == Approx(0.0).margin(1e-18));
  CHECK(found[1].kind == InteractionKind::long_range);
  CHECK(found[1].point_m.x() == Approx(0.9 * r + 1.2 * r).epsilon(1e-12));
}
