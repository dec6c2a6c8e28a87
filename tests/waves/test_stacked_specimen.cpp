// Stacking copies of a four-wall specimen into a column for the virtual bender test.
#include <catch2/catch.hpp>

#include "benderlab/dem/interaction_parameters.hpp"
#include "benderlab/dem/specimen.hpp"
#include "benderlab/waves/stacked_specimen.hpp"

#include <set>

using namespace benderlab;

namespace {

dem::System<2> small_specimen() {
  dem::GasSettings gas;
  gas.rod_count = 6;
  gas.spheres_per_rod = 5;
  gas.seed = 7;
  return dem::System<2>(dem::generate_gas(dem::thesis_table_3_1(0.5, 0.0), gas), {});
}

} // namespace

TEST_CASE("a stacked column repeats the specimen along z with its own rods and bonds", "[stack]") {
  const dem::System<2> one = small_specimen();
  const double height = dem::box_height_m(one);
  const dem::SceneState<2> column = waves::stack_specimen(one, 3);
  const std::size_t n = one.particles().size();
  REQUIRE(column.particles.size() == 3 * n);
  CHECK(column.bonds.size() == 3 * one.bonds().size());
  for (std::size_t i = 0; i < n; ++i) {
    CHECK(column.particles.position[2 * n + i].y() == Approx(one.particles().position[i].y() + 2 * height));
    CHECK(column.particles.position[2 * n + i].x() == one.particles().position[i].x());
    CHECK(column.particles.charge[n + i] == one.particles().charge[i]);
    CHECK(column.particles.mass[n + i] == Approx(one.particles().mass[i]).epsilon(1e-14));
  }
  std::set<std::int32_t> rods(column.particles.rod.begin(), column.particles.rod.end());
  CHECK(rods.size() == 18);
  // A bond joins spheres of one copy only.
  for (const dem::Bond& b : column.bonds) CHECK(b.first / n == b.second / n);
  const dem::System<2> tall(column, {});
  CHECK(dem::box_height_m(tall) == Approx(3 * height).epsilon(1e-12));
  CHECK(dem::box_width_m(tall) == Approx(dem::box_width_m(one)).epsilon(1e-12));
}

TEST_CASE("a column of one copy is the specimen, and zero copies are refused", "[stack]") {
  const dem::System<2> one = small_specimen();
  const dem::SceneState<2> same = waves::stack_specimen(one, 1);
  CHECK(same.particles.position == one.particles().position);
  CHECK(same.walls[1].offset_m == one.walls()[1].offset_m);
  CHECK_THROWS_WITH(waves::stack_specimen(one, 0), Catch::Contains("copies must be >= 1"));
}
