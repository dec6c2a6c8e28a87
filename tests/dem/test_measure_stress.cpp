// Particle-in-volume average stress against the wall stress of a static column and against
// single pairs whose force follows from the law in closed form (thesis eq. 3.1, 3.4).
#include <catch2/catch.hpp>

#include "benderlab/dem/measurements.hpp"
#include "benderlab/dem/rods.hpp"

#include <stdexcept>

using namespace benderlab::dem;

namespace {

constexpr double radius_m = 0.5e-6;
constexpr double kn_n_m = 1e3;
constexpr double gamma_n_kg_s = 5.7e-8;

template <int D> SphereSpec<D> sphere_at(const Vec<D>& x, std::int8_t charge = 0) {
  SphereSpec<D> s;
  s.position_m = x;
  s.radius_m = radius_m;
  s.density_kg_m3 = 2605.0;
  s.charge = charge;
  return s;
}

// The last axis is vertical (z): unit vector along it.
template <int D> Vec<D> up() { return Vec<D>::Unit(D - 1); }

// `count` spheres on a vertical line between a floor at z = 0 and a lid, every contact (walls
// included) overlapping by `overlap_m`: each sphere is pushed equally from above and below, at rest.
template <int D> SceneState<D> pressed_column(int count, double overlap_m, double& height_m) {
  SceneState<D> s;
  s.parameters = thesis_table_3_1(0.0, 0.0); // full law: friction and rolling springs start unloaded
  const double spacing = 2.0 * radius_m - overlap_m;
  height_m = 2.0 * (radius_m - overlap_m) + (count - 1) * spacing;
  for (int k = 0; k < count; ++k) {
    s.particles.add(sphere_at<D>(((radius_m - overlap_m) + k * spacing) * up<D>()));
  }
  s.walls.push_back({"floor", up<D>(), 0.0, {}, Vec<D>::Zero()});
  s.walls.push_back({"lid", -up<D>(), -height_m, {}, Vec<D>::Zero()});
  return s;
}

template <int D> void check_column_stress() {
  const double overlap = 0.01 * radius_m;
  double height = 0.0;
  const System<D> system(pressed_column<D>(5, overlap, height), {});
  // Loaded area of the column: one diameter wide, one diameter thick (pseudo-2-D slab).
  const double width = 2.0 * radius_m;
  const double thickness = 2.0 * radius_m;
  const double volume = width * thickness * height;
  const StressAverage<D> sigma = average_stress(system, volume);
  const double floor = wall_normal_stress(system, 0, width, thickness);
  const double lid = wall_normal_stress(system, 1, width, thickness);
  CHECK(floor == Approx(kn_n_m * overlap / (width * thickness)).epsilon(1e-9));
  CHECK(lid == Approx(floor).epsilon(1e-9));
  CHECK(sigma.mechanical(D - 1, D - 1) == Approx(floor).epsilon(1e-9));
  CHECK(sigma.total()(D - 1, D - 1) == Approx(floor).epsilon(1e-9));
  CHECK(sigma.mechanical(0, 0) == 0.0);
  CHECK(sigma.mechanical(0, D - 1) == 0.0);
  CHECK(sigma.coulomb.isZero(0.0));
  CHECK(sigma.bonds.isZero(0.0));
}

} // namespace

TEST_CASE("average stress of a pressed column at rest equals the floor and lid stress",
          "[dem][measurements][stress]") {
  check_column_stress<2>();
  check_column_stress<3>();
}

TEST_CASE("average stress of a contact includes the dashpot of the approach speed",
          "[dem][measurements][stress]") {
  InteractionParameters p;
  p.sphere_contact.normal_stiffness_n_m = kn_n_m;
  p.sphere_contact.normal_damping_kg_s = gamma_n_kg_s;
  const double overlap = 0.02 * radius_m;
  const double distance = 2.0 * radius_m - overlap;
  const double speed = 0.3; // m/s, closing
  SceneState<2> s;
  s.parameters = p;
  SphereSpec<2> left = sphere_at<2>(Vec<2>::Zero());
  SphereSpec<2> right = sphere_at<2>(Vec<2>(distance, 0.0));
  left.velocity_m_s = Vec<2>(speed, 0.0);
  s.particles.add(left);
  s.particles.add(right);
  const double volume = 1e-18;
  const StressAverage<2> sigma = average_stress(System<2>(s, {}), volume);
  // f_n = kn delta - gamma_n v_n with v_n = -speed (approaching): repulsive, compression positive.
  CHECK(sigma.mechanical(0, 0) == Approx(distance * (kn_n_m * overlap + gamma_n_kg_s * speed) / volume).epsilon(1e-12));
  CHECK(sigma.mechanical(1, 1) == 0.0);
}

TEST_CASE("average stress of charged spheres apart is the Coulomb ramp times the branch",
          "[dem][measurements][stress]") {
  const double k_coulomb = 0.5;
  const double gap = 0.3 * radius_m; // inside delta* = R
  const double distance = 2.0 * radius_m + gap;
  const double volume = 1e-18;
  for (const int unlike : {0, 1}) {
    SceneState<2> s;
    s.parameters = thesis_table_3_1(k_coulomb, 0.0);
    const auto other = static_cast<std::int8_t>(unlike == 1 ? 1 : -1);
    s.particles.add(sphere_at<2>(Vec<2>::Zero(), -1));
    s.particles.add(sphere_at<2>(Vec<2>(0.0, distance), other));
    const StressAverage<2> sigma = average_stress(System<2>(s, {}), volume);
    // eq. 3.4: |f| = kCoul (delta + delta*) for -delta* < delta < 0, repulsive for like charges.
    const double repulsion = (unlike == 1 ? -1.0 : 1.0) * k_coulomb * (radius_m - gap);
    CHECK(sigma.coulomb(1, 1) == Approx(distance * repulsion / volume).epsilon(1e-12));
    CHECK(sigma.coulomb(0, 0) == 0.0);
    CHECK(sigma.mechanical.isZero(0.0));
  }
}

TEST_CASE("average stress splits a charged contact into its mechanical and Coulomb parts",
          "[dem][measurements][stress]") {
  const double k_coulomb = 40.0; // air, Table 3.2
  const double overlap = 0.05 * radius_m;
  const double distance = 2.0 * radius_m - overlap;
  const double volume = 1e-18;
  SceneState<2> s;
  s.parameters = thesis_table_3_1(k_coulomb, 0.0);
  s.particles.add(sphere_at<2>(Vec<2>::Zero(), 1));
  s.particles.add(sphere_at<2>(Vec<2>(distance, 0.0), 1));
  const StressAverage<2> sigma = average_stress(System<2>(s, {}), volume);
  // In contact the ramp is at its plateau kCoul delta* (delta* = R), repulsive for like charges.
  CHECK(sigma.coulomb(0, 0) == Approx(distance * k_coulomb * radius_m / volume).epsilon(1e-12));
  CHECK(sigma.mechanical(0, 0) == Approx(distance * kn_n_m * overlap / volume).epsilon(1e-12));
  CHECK(sigma.total()(0, 0) == Approx(sigma.coulomb(0, 0) + sigma.mechanical(0, 0)).epsilon(1e-15));
}

TEST_CASE("average stress of a squeezed bond is its spring beyond the rest overlap",
          "[dem][measurements][stress]") {
  SceneState<2> s;
  s.parameters = thesis_table_3_1(0.0, 0.0);
  RodSpec<2> rod;
  rod.sphere_count = 2;
  rod.overlap_m = 1.1 * radius_m; // 0.1 R deeper than the rest overlap delta_bond = R
  add_rod(rod, s.particles, s.bonds);
  const double volume = 1e-18;
  const StressAverage<2> sigma = average_stress(System<2>(s, {}), volume);
  const double distance = 2.0 * radius_m - rod.overlap_m;
  CHECK(sigma.bonds(0, 0) == Approx(distance * kn_n_m * 0.1 * radius_m / volume).epsilon(1e-9));
  CHECK(sigma.mechanical.isZero(0.0));

  // At the rest overlap the bond carries nothing.
  SceneState<2> rest;
  rest.parameters = s.parameters;
  add_rod(RodSpec<2>{}, rest.particles, rest.bonds);
  const StressAverage<2> relaxed = average_stress(System<2>(rest, {}), volume);
  CHECK(relaxed.bonds.norm() < 1e-12 * distance * kn_n_m * radius_m / volume);
}

TEST_CASE("average stress rejects a volume that is not positive", "[dem][measurements][stress]") {
  double height = 0.0;
  const System<2> system(pressed_column<2>(2, 0.01 * radius_m, height), {});
  CHECK_THROWS_AS(average_stress(system, 0.0), std::invalid_argument);
  CHECK_THROWS_WITH(average_stress(system, -2.0), Catch::Contains("-2 m^3"));
}
