// A specimen made laterally periodic (specimen.hpp make_laterally_periodic): its box, its void
// ratio unchanged by moving a rod across the seam (the solid area is invariant under a periodic
// shift), the horizontal stress from the particle average, and the stages with and without side
// walls.
#include <catch2/catch.hpp>

#include "benderlab/dem/measurements.hpp"
#include "benderlab/dem/specimen.hpp"
#include "benderlab/dem/stages.hpp"

#include <cmath>

using namespace benderlab::dem;

namespace {

SceneState<2> gas_of(int rods) {
  GasSettings g;
  g.rod_count = rods;
  g.spheres_per_rod = 7;
  g.void_ratio = 8.0;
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
  CHECK(box_height_m(periodic) == box_height_m(walled));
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
  IsotropicCompressionSettings iso;
  CHECK_THROWS_WITH(compress_isotropically(periodic, iso), Catch::Contains("needs its side walls"));
  // Loading from the gas: the top wall comes down until both walls carry the target.
  OneDimensionalSettings load;
  load.target_stress_pa = 1e3;
  load.wall_step_m = 2e-10;
  const StageReport r = load_to_stress(periodic, load);
  CHECK(r.stop == StageStop::target_stress_reached);
  CHECK(std::min(r.vertical_stress_pa, r.bottom_stress_pa) >= 1e3);
  // Without side walls the horizontal stress is the particle average's sigma_xx.
  const double thickness = 2.0 * periodic.particles().largest_radius();
  const double sigma_xx = average_stress(periodic, box_area_m2(periodic) * thickness).total()(0, 0);
  CHECK(specimen_horizontal_stress_pa(periodic, thickness) == sigma_xx);
  CHECK(r.horizontal_stress_pa == Approx(sigma_xx).epsilon(1e-12));
}
