#include <catch2/catch.hpp>

#include "benderlab/dem/measurements.hpp"
#include "benderlab/dem/specimen.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

using namespace benderlab::dem;

namespace {

constexpr double radius_m = 0.5e-6;

// Water at pH 4 (Table 3.2: kCoul 0.5 N/m), edges positive.
GasSettings reduced_gas(int rods, std::uint64_t seed) {
  GasSettings g;
  g.rod_count = rods;
  g.seed = seed;
  g.charges = RodCharges::ends_positive;
  return g;
}

// Area of a straight rod by another route than the lens sum: the two end half-discs plus, between
// each pair of neighbouring centres d apart, the strip under the upper and over the lower circle
// arcs, 4 int_0^{d/2} sqrt(R^2 - u^2) du.
double rod_area_by_strips(int spheres, double radius, double overlap) {
  const double half = 0.5 * (2.0 * radius - overlap);
  const double quarter_strip =
      0.5 * half * std::sqrt(radius * radius - half * half) + 0.5 * radius * radius * std::asin(half / radius);
  return std::numbers::pi * radius * radius + (spheres - 1) * 4.0 * quarter_strip;
}

} // namespace

TEST_CASE("straight rod area agrees with the strip integral and the limits", "[dem][specimen]") {
  for (double overlap : {0.0, 0.3 * radius_m, radius_m}) {
    CHECK(straight_rod_area_m2(19, radius_m, overlap) ==
          Approx(rod_area_by_strips(19, radius_m, overlap)).epsilon(1e-13));
  }
  // Touching spheres share nothing; one sphere is one disc.
  CHECK(straight_rod_area_m2(19, radius_m, 0.0) == Approx(19 * std::numbers::pi * radius_m * radius_m).epsilon(1e-14));
  CHECK(straight_rod_area_m2(1, radius_m, radius_m) == Approx(std::numbers::pi * radius_m * radius_m).epsilon(1e-14));
  CHECK_THROWS_WITH(straight_rod_area_m2(19, radius_m, 1.5 * radius_m), Catch::Contains("must lie in [0, R"));
}

TEST_CASE("gas rods lie along x inside the walls without touching at void ratio 20", "[dem][specimen]") {
  const GasSettings g = reduced_gas(40, 11);
  const SceneState<2> scene = generate_gas(thesis_table_3_1(0.5, 0.0), g);
  const Particles<2>& p = scene.particles;
  REQUIRE(p.size() == 40u * 19u);
  CHECK(scene.bonds.size() == 40u * 18u);

  const double side = -scene.walls[index_of(BoxWall::top)].offset_m;
  CHECK(-scene.walls[index_of(BoxWall::right)].offset_m == side);
  const double closest = 2.0 * radius_m + g.gap_m;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (const Wall<2>& wall : scene.walls) {
      REQUIRE(wall.normal.dot(p.position[i]) - wall.offset_m >= radius_m + g.gap_m - 1e-15);
    }
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (p.rod[i] == p.rod[j]) {
        REQUIRE(p.position[j].y() == p.position[i].y()); // the long axis is x
        continue;
      }
      REQUIRE((p.position[i] - p.position[j]).norm() >= closest - 1e-15);
    }
  }

  // The union-of-discs area (measurements.hpp) is computed independently of the lens formula.
  CHECK(void_ratio(p, side * side) == Approx(20.0).margin(1e-9));
  const System<2> system(scene, {});
  CHECK(box_area_m2(system) == Approx(side * side).epsilon(1e-15));
  const Coordination c = coordination(system);
  CHECK(c.mechanical_contacts == 0u);
  CHECK(c.long_range_interactions == 0u);
  // Bonds rest exactly at their overlap but for rounding (kn R^2 is 2.5e-10 J).
  CHECK(std::abs(system.energies().elastic_j()) < 1e-25);
  CHECK(std::count(p.charge.begin(), p.charge.end(), 1) == 80); // two positive ends per rod
}

TEST_CASE("a tall gas box has the asked shape, the void ratio and every rod inside", "[dem][specimen]") {
  GasSettings g = reduced_gas(40, 11);
  g.height_to_width = 3.0;
  const SceneState<2> scene = generate_gas(thesis_table_3_1(0.5, 0.0), g);
  const double width = -scene.walls[index_of(BoxWall::right)].offset_m;
  const double height = -scene.walls[index_of(BoxWall::top)].offset_m;
  CHECK(height == Approx(3.0 * width).epsilon(1e-15));
  CHECK(scene.box.upper_m.x() == width);
  CHECK(scene.box.upper_m.y() == height);
  // Same rods, same void ratio, so the same area as the square box of the same settings.
  const SceneState<2> square = generate_gas(thesis_table_3_1(0.5, 0.0), reduced_gas(40, 11));
  const double side = -square.walls[index_of(BoxWall::top)].offset_m;
  CHECK(width * height == Approx(side * side).epsilon(1e-14));
  CHECK(void_ratio(scene.particles, width * height) == Approx(20.0).margin(1e-9));
  double highest = 0.0;
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    for (const Wall<2>& wall : scene.walls) {
      REQUIRE(wall.normal.dot(scene.particles.position[i]) - wall.offset_m >= radius_m + g.gap_m - 1e-15);
    }
    highest = std::max(highest, scene.particles.position[i].y());
  }
  CHECK(highest > side); // rods fill the tall box, not just its square bottom
  g.height_to_width = 0.0;
  CHECK_THROWS_WITH(generate_gas(thesis_table_3_1(0.5, 0.0), g), Catch::Contains("height to width ratio = 0"));
}

TEST_CASE("gas generation repeats with a seed and differs between seeds", "[dem][specimen]") {
  const InteractionParameters parameters = thesis_table_3_1(0.5, 0.0);
  const SceneState<2> a = generate_gas(parameters, reduced_gas(30, 5));
  const SceneState<2> b = generate_gas(parameters, reduced_gas(30, 5));
  const SceneState<2> c = generate_gas(parameters, reduced_gas(30, 6));
  CHECK(a.particles.position == b.particles.position);
  CHECK(a.particles.position != c.particles.position);
}

TEST_CASE("gas generation refuses settings it cannot build", "[dem][specimen]") {
  const InteractionParameters parameters = thesis_table_3_1(0.5, 0.0);
  GasSettings crowded = reduced_gas(30, 1);
  crowded.void_ratio = 0.2;
  crowded.attempts_per_rod = 200;
  CHECK_THROWS_WITH(generate_gas(parameters, crowded), Catch::Contains("found no free place"));
  GasSettings tiny = reduced_gas(1, 1);
  tiny.void_ratio = 0.5;
  CHECK_THROWS_WITH(generate_gas(parameters, tiny), Catch::Contains("does not fit in the box"));
  GasSettings none = reduced_gas(0, 1);
  CHECK_THROWS_WITH(generate_gas(parameters, none), Catch::Contains("rod count 0"));
  GasSettings negative = reduced_gas(10, 1);
  negative.void_ratio = -1.0;
  CHECK_THROWS_WITH(generate_gas(parameters, negative), Catch::Contains("void ratio = -1"));
  InteractionParameters deep = parameters;
  deep.bond_rest_overlap_m = 1.2 * radius_m;
  CHECK_THROWS_WITH(generate_gas(deep, reduced_gas(10, 1)), Catch::Contains("overlap"));
  CHECK_THROWS_WITH(specimen_box_walls(0.0, 1e-5), Catch::Contains("width 0 m"));
  CHECK_THROWS_WITH(specimen_box_walls(1e-5, -1.0), Catch::Contains("height -1 m"));
}
