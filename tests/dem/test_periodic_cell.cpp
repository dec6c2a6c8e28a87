// The periodic cell (periodic_cell.hpp, System::deform_periodic_box) against closed forms: a simple
// cubic lattice of touching spheres strained affinely (the stress of one contact per face), the
// exact geometry of the strain-rate stages, a rod carried rigidly across the boundary, and a
// compressed gas whose neighbour list must hold every touching pair.
#include <catch2/catch.hpp>

#include "benderlab/dem/measurements.hpp"
#include "benderlab/dem/periodic_cell.hpp"
#include "benderlab/dem/rods.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

using namespace benderlab::dem;

namespace {

constexpr double kn_n_m = 1e6;   // thesis Table B3, MercuryDPM units read as SI
constexpr double radius_m = 1.0;

InteractionParameters appendix_b_material(double coulomb_n_m) {
  InteractionParameters p;
  p.sphere_contact.normal_stiffness_n_m = kn_n_m;
  p.sphere_contact.normal_damping_kg_s = 48.8;
  p.sphere_contact.tangential_stiffness_n_m = 2.0 / 7.0 * kn_n_m;
  p.sphere_contact.friction_coefficient = 0.3;
  p.wall_contact = p.sphere_contact;
  p.coulomb = {coulomb_n_m, coulomb_n_m > 0.0 ? 1.0 : 0.0};
  return p;
}

// n^3 spheres on a simple cubic lattice of spacing a (2R: every sphere touches its six neighbours,
// through the periodic boundary too).
SceneState<3> lattice(int n, double a) {
  SceneState<3> s;
  s.parameters = appendix_b_material(0.0);
  s.box.upper_m = Vec<3>::Constant(n * a);
  s.box.periodic = {true, true, true};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        SphereSpec<3> sphere;
        sphere.position_m = Vec<3>(i + 0.5, j + 0.5, k + 0.5) * a;
        sphere.radius_m = radius_m;
        sphere.density_kg_m3 = 3.0 / (4.0 * M_PI);
        s.particles.add(sphere);
      }
    }
  }
  return s;
}

SceneState<3> touching_lattice(int n) { return lattice(n, 2.0 * radius_m); }

} // namespace

TEST_CASE("a lattice strained along x carries kn a eps / a'^2 on x only", "[dem][cell]") {
  System<3> system(touching_lattice(4), {});
  const double strain = -1e-3;
  system.deform_periodic_box(Vec<3>(strain, 0.0, 0.0));
  const double a = 2.0 * radius_m;
  const double spacing = a * (1.0 + strain);
  CHECK(system.box().length_m().x() == Approx(4.0 * spacing).epsilon(1e-14));
  // Every x-contact overlaps by a |eps|: per sphere one contact of branch a' across an a' a a face.
  const Eigen::Matrix3d sigma = average_stress(system, system.box().length_m().prod()).total();
  const double expected = kn_n_m * a * -strain * spacing / (spacing * a * a);
  CHECK(sigma(0, 0) == Approx(expected).epsilon(1e-9));
  CHECK(std::abs(sigma(1, 1)) < 1e-9 * expected);
  CHECK(std::abs(sigma(2, 2)) < 1e-9 * expected);
  CHECK(std::abs(sigma(0, 1)) < 1e-9 * expected);
}

TEST_CASE("1-D compression of the lattice: exact strain, stress and void ratio", "[dem][cell]") {
  System<3> system(touching_lattice(3), {});
  const double e0 = cell_void_ratio(system);
  CHECK(e0 == Approx(6.0 / M_PI - 1.0).epsilon(1e-12)); // simple cubic: (2R)^3 / (4/3 pi R^3) - 1
  CellOedometerSettings settings;
  settings.vertical_strain = 2e-3;
  settings.strain_rate_1_s = 2e-3 / (100 * system.time_step_s()); // about 100 steps
  settings.sample_interval_steps = 10;
  int samples = 0;
  const CellReport r = compress_cell_vertically(system, settings, {}, [&](const System<3>&) { ++samples; });
  const double achieved = -std::expm1(-settings.strain_rate_1_s * system.time_step_s() * static_cast<double>(r.steps));
  CHECK(achieved >= settings.vertical_strain);
  CHECK(achieved < settings.vertical_strain * 1.02);
  CHECK(samples == static_cast<int>((r.steps + 9) / 10));
  CHECK(r.stop == StageStop::strain_reached);
  // The lattice stays symmetric, so every sphere rests: the stress is the affine one.
  const double a = 2.0 * radius_m;
  CHECK(r.state.stress_pa(2, 2) == Approx(kn_n_m * a * achieved / (a * a)).epsilon(1e-6));
  CHECK(std::abs(r.state.stress_pa(0, 0)) < 1e-6 * r.state.stress_pa(2, 2));
  CHECK(r.state.void_ratio == Approx((1.0 + e0) * (1.0 - achieved) - 1.0).epsilon(1e-12));
  CHECK(r.state.contacts_per_sphere == Approx(2.0)); // only the z-contacts overlap
}

TEST_CASE("box deformation moves a rod rigidly, across the periodic boundary", "[dem][cell]") {
  SceneState<3> s;
  s.parameters = appendix_b_material(0.0);
  s.parameters.bond_rest_overlap_m = radius_m;
  s.box.upper_m = Vec<3>::Constant(40.0);
  s.box.periodic = {true, true, true};
  RodSpec<3> rod;
  rod.centre_m = Vec<3>(39.5, 10.0, 30.0); // its spheres wrap to x near 0
  rod.axis = Vec<3>::UnitX();
  rod.sphere_count = 5;
  rod.radius_m = radius_m;
  rod.density_kg_m3 = 1.0;
  rod.overlap_m = radius_m;
  add_rod(rod, s.particles, s.bonds);
  System<3> system(s, {});
  const auto separations = [&] {
    std::vector<Vec<3>> d;
    for (const Bond& b : system.bonds()) {
      d.push_back(minimum_image(system.box(), Vec<3>(system.particles().position[b.second] - system.particles().position[b.first])));
    }
    return d;
  };
  const std::vector<Vec<3>> before = separations();
  const Vec<3> first_before = system.particles().position[0];
  const Vec<3> strain(-0.1, 0.05, -0.2);
  system.deform_periodic_box(strain);
  const std::vector<Vec<3>> after = separations();
  for (std::size_t b = 0; b < before.size(); ++b) CHECK((after[b] - before[b]).norm() < 1e-12);
  // The rod's centre (39.5, 10, 30) moves with the field about the box centre (20, 20, 20).
  const Vec<3> shift = strain.cwiseProduct(Vec<3>(39.5, 10.0, 30.0) - Vec<3>::Constant(20.0));
  const Vec<3> moved = minimum_image(system.box(), Vec<3>(system.particles().position[0] - first_before - shift));
  CHECK(moved.norm() < 1e-12);
  CHECK(system.box().lower_m.x() == Approx(20.0 - 18.0));
  CHECK(system.box().upper_m.z() == Approx(20.0 + 16.0));
}

TEST_CASE("box deformation refuses walls' axes and impossible strains", "[dem][cell]") {
  SceneState<3> s = touching_lattice(3);
  s.box.periodic = {true, true, false};
  System<3> system(s, {});
  CHECK_THROWS_WITH(system.deform_periodic_box(Vec<3>(0.0, 0.0, -0.1)),
                    Catch::Contains("axis 2") && Catch::Contains("only periodic axes"));
  CHECK_THROWS_WITH(system.deform_periodic_box(Vec<3>(-1.0, 0.0, 0.0)), Catch::Contains("> -1"));
  CHECK_THROWS_AS(system.deform_periodic_box(Vec<3>(NAN, 0.0, 0.0)), std::invalid_argument);
  // 6 m -> 4.2 m: below two cut-offs of 2.2 m, which the neighbour search needs.
  CHECK_THROWS_WITH(system.deform_periodic_box(Vec<3>(-0.3, 0.0, 0.0)), Catch::Contains("below two cut-offs"));
  CHECK(system.box().length_m().x() == Approx(6.0)); // nothing changed
}

TEST_CASE("a lattice compressed at a strain rate lists its pairs before they touch", "[dem][cell]") {
  // Gaps of R/2 and a skin of R/5: no pair is listed at the start, and nothing but the box moves
  // the spheres until they touch, so only the deformation's own budget can rebuild the list.
  System<3> system(lattice(4, 2.5 * radius_m), {});
  REQUIRE(system.neighbours().pair_count() == 0);
  const double side0 = system.box().length_m().x();
  CellIsotropicSettings settings;
  settings.strain_rate_1_s = 2.0;
  settings.spring_energy_target_j = 100.0;
  std::size_t missed = 0, touching = 0;
  const CellReport r = compress_cell_isotropically(system, settings, {}, [&](const System<3>& s) {
    const auto& list = s.neighbours();
    std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
    for (std::uint32_t i = 0; i + 1 < list.first.size(); ++i) {
      for (std::uint32_t k = list.first[i]; k < list.first[i + 1]; ++k) listed.insert({i, list.partner[k]});
    }
    for (const auto& pair : brute_force_pairs(s.box(), s.particles(), 0.0)) {
      ++touching;
      if (!listed.count(pair)) ++missed;
    }
  });
  CHECK(touching > 0);
  CHECK(missed == 0);
  CHECK(r.stop == StageStop::fluid_solid_transition);
  CHECK(r.state.spring_energy_j >= settings.spring_energy_target_j);
  CHECK(r.state.contacts_per_sphere == Approx(6.0));
  // Constant true strain rate: the side is exactly L0 exp(-rate t).
  const double t = static_cast<double>(r.steps) * system.time_step_s();
  CHECK(system.box().length_m().x() == Approx(side0 * std::exp(-settings.strain_rate_1_s * t)).epsilon(1e-9));
  // Isotropic: the three normal stresses agree.
  CHECK(r.state.stress_pa(0, 0) == Approx(r.state.stress_pa(2, 2)).epsilon(1e-6));
}

TEST_CASE("the gas of spheres: void ratio, gaps, seed and a Fuller grading", "[dem][cell]") {
  const InteractionParameters p = appendix_b_material(10.0);
  SphereCellSettings gas;
  gas.sphere_count = 200;
  const SceneState<3> a = generate_sphere_cell(p, gas);
  const System<3> system(a, {});
  CHECK(cell_void_ratio(system) == Approx(20.0).epsilon(1e-12));
  double closest = INFINITY;
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    for (std::size_t j = i + 1; j < a.particles.size(); ++j) {
      const double gap = minimum_image(a.box, Vec<3>(a.particles.position[i] - a.particles.position[j])).norm() - 2.0;
      closest = std::min(closest, gap);
    }
  }
  CHECK(closest >= 1.0); // the Coulombian range: no pair interacts at the start
  CHECK(a.particles.charge[7] == -1);
  CHECK(generate_sphere_cell(p, gas).particles.position == a.particles.position);
  gas.seed = 2;
  CHECK(generate_sphere_cell(p, gas).particles.position != a.particles.position);

  // Fuller, n = 0.5, d in [0.2, 1] x d_max: the mass finer than d is (d^n - d_min^n) / (d_max^n - d_min^n).
  gas.sphere_count = 10000;
  gas.void_ratio = 30.0;
  gas.smallest_radius_m = 0.2;
  gas.gap_m = 0.0;
  const SceneState<3> graded = generate_sphere_cell(p, gas);
  for (double d : {0.3, 0.5, 0.8}) {
    double finer = 0.0, total = 0.0;
    for (double r : graded.particles.radius) {
      CHECK(r >= 0.2);
      CHECK(r <= 1.0);
      total += r * r * r;
      if (r < d) finer += r * r * r;
    }
    const double expected = (std::sqrt(d) - std::sqrt(0.2)) / (1.0 - std::sqrt(0.2));
    CHECK(finer / total == Approx(expected).margin(0.04));
  }
  gas.fuller_exponent = 3.0; // the number of spheres would no longer fall with the size
  CHECK_THROWS_WITH(generate_sphere_cell(p, gas), Catch::Contains("Fuller exponent 3 must lie in (0, 3)"));
  gas.fuller_exponent = 0.5;
  gas.smallest_radius_m = 1.5;
  CHECK_THROWS_WITH(generate_sphere_cell(p, gas), Catch::Contains("smallest radius 1.5 m must be below"));
}
