#include <catch2/catch.hpp>

#include "benderlab/dem/neighbour_list.hpp"
#include "dem/dem_scenes.hpp"

#include <random>

using namespace dem_test;

namespace {

template <int D> Particles<D> random_cloud(const Box<D>& box, int count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Particles<D> p;
  for (int k = 0; k < count; ++k) {
    SphereSpec<D> s;
    for (int a = 0; a < D; ++a) s.position_m[a] = box.lower_m[a] + unit(random) * (box.upper_m[a] - box.lower_m[a]);
    s.radius_m = 0.5e-6 * (0.7 + 0.6 * unit(random));
    s.density_kg_m3 = 2605.0;
    s.rod = k % 5 == 0 ? no_rod : k / 5; // groups of four spheres share a rod and never pair
    p.add(s);
  }
  return p;
}

template <int D>
std::vector<std::pair<std::uint32_t, std::uint32_t>> listed_pairs(const NeighbourList<D>& list) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t i = 0; i + 1 < list.first.size(); ++i) {
    for (std::uint32_t k = list.first[i]; k < list.first[i + 1]; ++k) pairs.emplace_back(i, list.partner[k]);
  }
  return pairs;
}

// The near pairs, those that may touch before the next rebuild, sphere by sphere as near_first says.
template <int D>
std::vector<std::pair<std::uint32_t, std::uint32_t>> near_pairs(const NeighbourList<D>& list) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t i = 0; i + 1 < list.near_first.size(); ++i) {
    for (std::uint32_t m = list.near_first[i]; m < list.near_first[i + 1]; ++m) {
      const std::uint32_t k = list.near[m];
      if (list.owner[k] != i) return {}; // a near pair filed under another sphere
      pairs.emplace_back(i, list.partner[k]);
    }
  }
  return pairs;
}

template <int D> void compare_with_brute_force(const Box<D>& box, int count, unsigned seed) {
  const Particles<D> p = random_cloud(box, count, seed);
  NeighbourSearchSettings settings;
  settings.interaction_range_m = 0.5e-6;
  settings.skin_m = 0.1e-6;
  NeighbourList<D> list;
  build_neighbour_list(box, p, settings, list);
  const auto expected = brute_force_pairs(box, p, settings.interaction_range_m + settings.skin_m);
  CHECK(expected.size() > static_cast<std::size_t>(count) / 2); // the test sees pairs at all
  CHECK(listed_pairs(list) == expected);
  // Near: surfaces within the skin, a minority of the pairs when the Coulombian range is longer.
  const auto near_expected = brute_force_pairs(box, p, settings.skin_m);
  CHECK(near_expected.size() > 10);
  CHECK(near_expected.size() < expected.size() / 2);
  CHECK(near_pairs(list) == near_expected);
}

} // namespace

TEST_CASE("the cell list finds the pairs a brute-force search finds in pseudo-2-D", "[dem][neighbours]") {
  Box<2> box;
  box.upper_m = Vec<2>(40e-6, 25e-6);
  compare_with_brute_force(box, 900, 1);
}

TEST_CASE("the cell list finds the pairs a brute-force search finds in a periodic 3-D box",
          "[dem][neighbours]") {
  for (double side : {6.2e-6, 9.5e-6, 20e-6}) { // two, three and many cells per axis
    Box<3> box;
    box.upper_m = Vec<3>(side, side, side);
    box.periodic = {true, true, true};
    compare_with_brute_force(box, static_cast<int>(600 * std::pow(side / 20e-6, 3)) + 40, 2);
  }
  Box<3> mixed; // periodic in x and y only
  mixed.upper_m = Vec<3>(12e-6, 12e-6, 12e-6);
  mixed.periodic = {true, true, false};
  compare_with_brute_force(mixed, 300, 3);
}

TEST_CASE("a periodic box shorter than two cut-offs is refused", "[dem][neighbours]") {
  Box<2> box;
  box.upper_m = Vec<2>(3e-6, 20e-6);
  box.periodic = {true, false};
  const Particles<2> p = random_cloud(box, 20, 4);
  NeighbourList<2> list;
  CHECK_THROWS_WITH(build_neighbour_list(box, p, {0.5e-6, 0.1e-6, false, false}, list),
                    Catch::Contains("shorter than two cut-offs"));
}

TEST_CASE("contact history survives a rebuild of the neighbour list", "[dem][neighbours]") {
  Box<2> box;
  box.upper_m = Vec<2>(30e-6, 30e-6);
  Particles<2> p = random_cloud(box, 400, 5);
  const NeighbourSearchSettings settings{0.0, 0.2e-6, true, false};
  NeighbourList<2> list;
  build_neighbour_list(box, p, settings, list);
  for (std::size_t k = 0; k < list.pair_count(); ++k) list.tangential_spring_m[k] = Vec<2>(double(k), 1.0);
  const auto before = listed_pairs(list);
  for (auto& x : p.position) x += Vec<2>(0.05e-6, -0.03e-6);
  p.position[7] += Vec<2>(3e-6, 0.0); // sphere 7 meets new partners and leaves old ones
  build_neighbour_list(box, p, settings, list);
  std::size_t kept = 0;
  const auto after = listed_pairs(list);
  for (std::size_t k = 0; k < after.size(); ++k) {
    const auto old = std::find(before.begin(), before.end(), after[k]);
    if (old == before.end()) {
      CHECK(list.tangential_spring_m[k].isZero(0.0));
    } else {
      CHECK(list.tangential_spring_m[k].x() == double(old - before.begin()));
      ++kept;
    }
  }
  CHECK(kept > 0);
  CHECK(kept < after.size());
}
