// Stacking copies of a four-wall specimen into a column, and tiling a laterally periodic one into
// a wider row, for the virtual bender test.
#include <catch2/catch.hpp>

#include "benderlab/dem/interaction_parameters.hpp"
#include "benderlab/dem/measurements.hpp"
#include "benderlab/dem/rods.hpp"
#include "benderlab/dem/stages.hpp"
#include "benderlab/dem/specimen.hpp"
#include "benderlab/waves/stacked_specimen.hpp"

#include <algorithm>
#include <cmath>
#include <set>

using namespace benderlab;

namespace {

// A four-wall gas of water pH 4 rods.
dem::System<2> gas_specimen(int rods, int spheres_per_rod, double void_ratio, std::uint64_t seed) {
  dem::GasSettings gas;
  gas.rod_count = rods;
  gas.spheres_per_rod = spheres_per_rod;
  gas.void_ratio = void_ratio;
  gas.seed = seed;
  return dem::System<2>(dem::generate_gas(dem::thesis_table_3_1(0.5, 0.0), gas), {});
}

dem::System<2> small_specimen() { return gas_specimen(6, 5, dem::GasSettings{}.void_ratio, 7); }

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

namespace {

// A laterally periodic specimen loaded to 1 kPa: contacts (with history) and rods across the seam.
dem::System<2> loaded_periodic_specimen() {
  dem::System<2> periodic(dem::make_laterally_periodic(gas_specimen(12, 7, 8.0, 4)), {});
  dem::OneDimensionalSettings load;
  load.target_stress_pa = 1e3;
  load.wall_step_m = 2e-10;
  REQUIRE(dem::load_to_stress(periodic, load).stop == dem::StageStop::target_stress_reached);
  return periodic;
}

double largest_force(const dem::Particles<2>& p) {
  double largest = 0.0;
  for (const auto& f : p.force) largest = std::max(largest, f.norm());
  return largest;
}

} // namespace

TEST_CASE("a tiled row repeats a laterally periodic specimen along x, seam contacts included", "[stack][tile]") {
  const dem::System<2> one = loaded_periodic_specimen();
  const double width = dem::box_width_m(one);
  const std::size_t n = one.particles().size();
  // The cases that matter are there: a contact with history across the seam, a rod across it.
  const std::vector<dem::Vec<2>> whole = dem::unwrapped_rod_positions(one.box(), one.particles());
  const dem::SceneState<2> state = one.state();
  bool seam_contact = false;
  for (const auto& h : state.pair_history)
    seam_contact |= std::abs(whole[h.first].x() - whole[h.second].x()) > 0.5 * width && !h.tangential_spring_m.isZero(0.0);
  REQUIRE(seam_contact);
  bool seam_rod = false;
  for (std::size_t i = 0; i < n; ++i) seam_rod |= std::abs(whole[i].x() - one.particles().position[i].x()) > 0.5 * width;
  REQUIRE(seam_rod);

  constexpr int copies = 3;
  const dem::System<2> row(waves::tile_specimen(one, copies), {});
  REQUIRE(row.particles().size() == copies * n);
  CHECK(row.bonds().size() == copies * one.bonds().size());
  CHECK(dem::box_width_m(row) == Approx(copies * width).epsilon(1e-14));
  CHECK(dem::box_height_m(row) == dem::box_height_m(one));
  std::set<std::int32_t> rods(row.particles().rod.begin(), row.particles().rod.end());
  CHECK(rods.size() == copies * 12);
  const double thickness = 1e-6;
  for (std::size_t wall : {0u, 1u}) {
    CHECK(dem::wall_normal_stress(row, wall, copies * width, thickness) ==
          Approx(dem::wall_normal_stress(one, wall, width, thickness)).epsilon(1e-9));
  }
  // Not to 1e-9: the specimen's own void ratio counts the overlap of two discs touching across
  // its seam twice (measured 4e-7 of e here), the row only at its own seam.
  CHECK(dem::specimen_void_ratio(row) == Approx(dem::specimen_void_ratio(one)).epsilon(1e-5));
  CHECK(row.mechanical_contact_count() == copies * one.mechanical_contact_count());

  // The specimen's last forces carry over; where each sphere sits.
  for (int c = 0; c < copies; ++c) {
    for (std::size_t i = 0; i < n; ++i) {
      CHECK(row.particles().force[c * n + i] == one.particles().force[i]);
      // Rods whole: a sphere past the seam sits in the next copy's stretch of x.
      const dem::Vec<2> shift = dem::minimum_image(
          row.box(), dem::Vec<2>(row.particles().position[c * n + i] - whole[i] - dem::Vec<2>(c * width, 0.0)));
      CHECK(shift.norm() < 1e-15);
    }
  }

  // One step on, the forces are computed from the contacts and their history: copy c's sphere k
  // feels what sphere k feels in the specimen, across the seam too (a wrong partner or sign of a
  // seam contact's spring is an error of the order of its force).
  dem::System<2> single = one;
  dem::System<2> tiled = row;
  single.step();
  tiled.step();
  const double scale = largest_force(single.particles());
  double worst = 0.0;
  double largest_torque = 0.0, worst_torque = 0.0; // the rolling springs act through torques only
  for (int c = 0; c < copies; ++c) {
    for (std::size_t i = 0; i < n; ++i) {
      worst = std::max(worst, (tiled.particles().force[c * n + i] - single.particles().force[i]).norm());
      largest_torque = std::max(largest_torque, std::abs(single.particles().torque[i]));
      worst_torque = std::max(worst_torque, std::abs(tiled.particles().torque[c * n + i] -
                                                     single.particles().torque[i]));
    }
  }
  CHECK(worst < 1e-9 * scale);
  REQUIRE(largest_torque > 0.0);
  CHECK(worst_torque < 1e-9 * largest_torque);

  // And so it goes on: 2,000 steps later the copies still follow the specimen.
  for (int k = 1; k < 2000; ++k) {
    single.step();
    tiled.step();
  }
  double drift = 0.0;
  for (int c = 0; c < copies; ++c) {
    for (std::size_t i = 0; i < n; ++i) {
      dem::Vec<2> d = tiled.particles().position[c * n + i] - single.particles().position[i];
      d.x() -= width * std::round(d.x() / width); // the specimen wraps at its own period
      drift = std::max(drift, d.norm());
    }
  }
  CHECK(drift < 1e-12 * one.particles().radius[0]);
}

TEST_CASE("a row of one copy is the specimen; walled specimens and zero copies are refused", "[stack][tile]") {
  const dem::System<2> one = loaded_periodic_specimen();
  CHECK(waves::tile_specimen(one, 1).particles.position == one.particles().position);
  CHECK_THROWS_WITH(waves::tile_specimen(one, 0), Catch::Contains("copies must be >= 1"));
  CHECK_THROWS_WITH(waves::tile_specimen(small_specimen(), 2), Catch::Contains("has side walls"));
}
