// Laterally periodic specimens: made from a walled one (make_laterally_periodic) or generated so
// (GasSettings::laterally_periodic). Their box, the void ratio unchanged by moving a rod across
// the seam (the solid area is invariant under a periodic shift), the horizontal stress from the
// particle average, and the stages without side walls: the periodic width shrinks with the height.
#include <catch2/catch.hpp>

#include "benderlab/dem/measurements.hpp"
#include "benderlab/dem/rods.hpp"
#include "benderlab/dem/specimen.hpp"
#include "benderlab/dem/stages.hpp"

#include <cmath>

using namespace benderlab::dem;

namespace {

SceneState<2> gas_of(int rods, bool periodic = false, double void_ratio = 8.0) {
  GasSettings g;
  g.rod_count = rods;
  g.spheres_per_rod = 7;
  g.void_ratio = void_ratio;
  g.laterally_periodic = periodic;
  g.seed = 4;
  return generate_gas(thesis_table_3_1(0.5, 0.0), g);
}

} // namespace

TEST_CASE("making a specimen laterally periodic keeps the box and the void ratio", "[dem][specimen][periodic]") {
  const System<2> walled(gas_of(20), {});
  const System<2> periodic(make_laterally_periodic(walled), {});
  CHECK(has_side_walls(walled));
  CHECK_FALSE(has_side_walls(periodic));
  CHECK(periodic.walls().size() == 2);
  CHECK(periodic.box().periodic[0]);
  CHECK_FALSE(periodic.box().periodic[1]);
  CHECK(box_width_m(periodic) == Approx(box_width_m(walled)).epsilon(1e-14));
  CHECK(specimen_void_ratio(periodic) == Approx(specimen_void_ratio(walled)).epsilon(1e-12));
  CHECK_THROWS_WITH(make_laterally_periodic(periodic), Catch::Contains("laterally periodic already"));

  // Rod 0 moved by half the period: its spheres now straddle the seam (wrapped to both sides), and
  // its area, bonds' lenses included, must still count once.
  SceneState<2> shifted = periodic.state();
  const double width = box_width_m(periodic);
  for (std::size_t i = 0; i < shifted.particles.size(); ++i) {
    if (shifted.particles.rod[i] == 0) shifted.particles.position[i].x() += 0.5 * width;
  }
  const System<2> across(shifted, {});
  bool straddles = false;
  double low = INFINITY, high = -INFINITY;
  for (std::size_t i = 0; i < across.particles().size(); ++i) {
    if (across.particles().rod[i] != 0) continue;
    low = std::min(low, across.particles().position[i].x());
    high = std::max(high, across.particles().position[i].x());
  }
  straddles = high - low > 0.5 * width;
  REQUIRE(straddles);
  CHECK(specimen_void_ratio(across) == Approx(specimen_void_ratio(periodic)).epsilon(1e-9));
  // Taken as they lie, the wrapped spheres would count a bond's lens twice: a smaller void ratio.
  CHECK(void_ratio(across.particles(), box_area_m2(across)) < specimen_void_ratio(across) - 1e-4);
}

TEST_CASE("a laterally periodic specimen loads without side walls", "[dem][specimen][periodic]") {
  SceneState<2> walled = gas_of(12);
  System<2> periodic(make_laterally_periodic(System<2>(walled, {})), {});
  // Loading from the gas: the top wall comes down until both walls carry the target.
  OneDimensionalSettings load;
  load.target_stress_pa = 1e3;
  load.wall_step_m = 2e-10;
  const StageReport r = load_to_stress(periodic, load);
  CHECK(r.stop == StageStop::target_stress_reached);
  CHECK(std::min(r.vertical_stress_pa, r.bottom_stress_pa) >= 1e3);
  // Without side walls the stage reports the particle average's sigma_xx as the horizontal stress
  // (a walled specimen reports its right wall's).
  const double thickness = 2.0 * periodic.particles().largest_radius();
  const double sigma_xx = average_stress(periodic, box_area_m2(periodic) * thickness).total()(0, 0);
  CHECK(r.horizontal_stress_pa == Approx(sigma_xx).epsilon(1e-12));
}

TEST_CASE("a laterally periodic gas: rods across the seam, none within the gap of another", "[dem][specimen][periodic]") {
  const SceneState<2> scene = gas_of(40, true, 20.0);
  const System<2> gas(scene, {});
  CHECK_FALSE(has_side_walls(gas));
  CHECK(specimen_void_ratio(gas) == Approx(20.0).epsilon(1e-9));
  const Particles<2>& p = gas.particles();
  double closest = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (p.rod[i] == p.rod[j]) continue;
      closest = std::min(closest, minimum_image(gas.box(), Vec<2>(p.position[i] - p.position[j])).norm());
    }
  }
  CHECK(closest >= 2.0 * 0.5e-6 + 0.5e-6 - 1e-15); // 2R + the gap, through the seam too
  std::size_t across = 0; // rods with spheres on both sides of the seam
  for (std::int32_t rod = 0; rod < 40; ++rod) {
    double low = INFINITY, high = -INFINITY;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.rod[i] != rod) continue;
      low = std::min(low, p.position[i].x());
      high = std::max(high, p.position[i].x());
    }
    if (high - low > 0.5 * box_width_m(gas)) ++across;
  }
  CHECK(across > 0);
}

TEST_CASE("isotropic compression of a laterally periodic gas keeps the box shape", "[dem][specimen][periodic]") {
  System<2> system(gas_of(24, true, 20.0), {});
  const double width = box_width_m(system), height = box_height_m(system);
  IsotropicCompressionSettings settings;
  settings.wall_speed_m_s = 10.0;
  settings.max_steps = 400'000;
  const StageReport r = compress_isotropically(system, settings);
  CHECK(r.stop == StageStop::fluid_solid_transition);
  CHECK(r.why.find("sigma_xx") != std::string::npos);
  CHECK(r.horizontal_stress_pa > 0.0);
  // The top wall travelled speed x time; the periodic width shrank in proportion.
  const double travel = settings.wall_speed_m_s * static_cast<double>(r.steps) * system.time_step_s();
  CHECK(box_height_m(system) == Approx(height - travel).epsilon(1e-9));
  CHECK(box_width_m(system) / box_height_m(system) == Approx(width / height).epsilon(1e-9));
  CHECK(r.void_ratio < 5.0);
  CHECK(system.walls()[1].motion.velocity_m_s == 0.0);
}

TEST_CASE("a rod longer than half the periodic width is taken whole across the seam", "[dem][specimen][periodic]") {
  // 19 spheres 0.5 um apart: 9 um from end to end in a 12 um period, centred on the seam.
  Box<2> box;
  box.upper_m = Vec<2>(12e-6, 20e-6);
  box.periodic = {true, false};
  Particles<2> p;
  std::vector<Bond> bonds;
  RodSpec<2> rod;
  rod.centre_m = Vec<2>(12e-6, 5e-6);
  add_rod(rod, p, bonds);
  for (auto& x : p.position) wrap_into_box(box, x);
  const std::vector<Vec<2>> whole = unwrapped_rod_positions(box, p);
  for (std::size_t i = 1; i < whole.size(); ++i) {
    CHECK((whole[i] - whole[i - 1] - Vec<2>(0.5e-6, 0.0)).norm() < 1e-15);
  }
  // Taken against the first sphere instead, the far half would fold back across the seam.
  const Vec<2> folded = whole.front() + minimum_image(box, Vec<2>(p.position.back() - p.position.front()));
  CHECK((folded - whole.back()).norm() > 1e-6);
}
