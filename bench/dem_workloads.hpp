#pragma once
// DEM benchmark scenes: dense pseudo-2-D packings of thesis kaolin rods (19 spheres of R = 0.5 um,
// bonded at an overlap of R, so 10 um long and 1 um thick) in a box closed by four walls, with the
// pH 4 charges (positive ends, negative faces). Deterministic: the only randomness, the rod
// velocities, comes from a seeded std::mt19937_64, whose output the standard fixes.
//
// Layout (x along the rods, z across the rows):
//   - in a row, rods follow each other end to end with a gap of R (one sphere spacing, at the edge
//     of the Coulombian range), so every sphere centre lies on one lattice of spacing R along x;
//   - odd rows are shifted by 10 R (about half a rod), so each rod bridges two rods of the
//     neighbouring rows and, the lattice being shared, its spheres sit right above theirs;
//   - every row touches the next (centres 2 R - overlap apart: one mechanical contact per column)
//     and the bottom and top walls press on the outer rows with the same overlap. Rows with gaps
//     between them do not stay dense: the faces' repulsion opens the touching rows within ~25
//     steps (in a trial, 2,650 contacts fell to 41 in 200 steps), so the walls hold the whole
//     stack together. The sphere diagonally above lies 0.24 R apart and the next but one 0.83 R:
//     several pairs per sphere inside the Coulombian range R;
//   - the left and right walls touch the row ends; each rod moves rigidly at 1 mm/s in a random
//     direction, so contacts open and close from the first step.
#include "benderlab/dem/interaction_parameters.hpp"
#include "benderlab/dem/neighbour_list.hpp"
#include "benderlab/dem/rods.hpp"
#include "benderlab/dem/system.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <utility>

namespace dem_bench {

using namespace benderlab::dem;

// How much of the contact law a variant uses, on the same packing: the saving of switching parts
// off is what the "pay only for what the scene uses" benchmarks show.
enum class Law {
  full,        // Table 3.1: normal, tangential and rolling springs, pH 4 charges (kCoul 0.5 N/m)
  no_charges,  // the same with kCoul = 0: the charges stay on the spheres but exert no force
  normal_only, // kt = k_ro = 0 and kCoul = 0: normal spring-dashpot only
};

struct RodPacking {
  int rods_per_row = 10;
  int rows = 30;
  // 0.01 R: kn * overlap = 5 uN per contact, 20 x the largest Coulombian force, so the charges
  // cannot pull the stack apart.
  double row_overlap_m = 5e-9;
  double rod_speed_m_s = 1e-3;
  std::uint64_t seed = 20240604;
};

// The thesis workload: 300 rods = 5,700 spheres.
inline RodPacking thesis_packing() { return {}; }

// Ten times the thesis workload: 3,000 rods = 57,000 spheres, the same row length to height ratio.
inline RodPacking x10_packing() {
  RodPacking packing;
  packing.rods_per_row = 30;
  packing.rows = 100;
  return packing;
}

inline constexpr double rod_sphere_radius_m = 0.5e-6;
inline constexpr int spheres_per_rod = 19;
// Table 3.2, water at pH 4: kCoul = 0.5 N/m. Background damping as in the thesis's settling stage.
inline constexpr double ph4_coulomb_stiffness_n_m = 0.5;
inline constexpr double settling_damping_kg_s = 3.16e-10;

inline InteractionParameters law_parameters(Law law) {
  const bool charged = law == Law::full;
  InteractionParameters p = thesis_table_3_1(charged ? ph4_coulomb_stiffness_n_m : 0.0, settling_damping_kg_s);
  if (law == Law::normal_only) {
    for (ContactParameters* c : {&p.sphere_contact, &p.wall_contact}) {
      c->tangential_stiffness_n_m = 0.0;
      c->tangential_damping_kg_s = 0.0;
      c->rolling_stiffness_n_m = 0.0;
      c->rolling_damping_kg_s = 0.0;
    }
  }
  return p;
}

// Uniform in [0, 1) from the top 53 bits, the same on every standard library.
inline double unit_uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

inline Wall<2> fixed_wall(std::string name, Vec<2> normal, double offset_m) {
  Wall<2> wall;
  wall.name = std::move(name);
  wall.normal = normal;
  wall.offset_m = offset_m;
  return wall;
}

inline SceneState<2> rod_packing_scene(const RodPacking& packing, Law law) {
  constexpr double r = rod_sphere_radius_m;
  const double rod_period_m = 21.0 * r; // 20 R long plus the end gap R
  const double row_shift_m = 10.0 * r;
  const double row_pitch_m = 2.0 * r - packing.row_overlap_m;

  SceneState<2> scene;
  scene.parameters = law_parameters(law);
  std::mt19937_64 rng(packing.seed);
  double row_z_m = r - packing.row_overlap_m; // bottom wall at z = 0
  for (int row = 0; row < packing.rows; ++row) {
    if (row > 0) row_z_m += row_pitch_m;
    const double shift_m = row % 2 == 1 ? row_shift_m : 0.0;
    for (int k = 0; k < packing.rods_per_row; ++k) {
      RodSpec<2> rod;
      rod.centre_m = {shift_m + k * rod_period_m + 10.0 * r, row_z_m}; // left wall at x = 0
      rod.radius_m = r;
      rod.overlap_m = scene.parameters.bond_rest_overlap_m;
      rod.sphere_count = spheres_per_rod;
      rod.charges = RodCharges::ends_positive;
      const double angle = 2.0 * std::numbers::pi * unit_uniform(rng);
      rod.velocity_m_s = packing.rod_speed_m_s * Vec<2>(std::cos(angle), std::sin(angle));
      add_rod(rod, scene.particles, scene.bonds);
    }
  }
  // Odd rows end 10 R further right than even ones, and the last rod ends R short of its period.
  const double width_m = packing.rods_per_row * rod_period_m - r + (packing.rows > 1 ? row_shift_m : 0.0);
  const double height_m = row_z_m + r - packing.row_overlap_m;
  scene.box.lower_m = {0.0, 0.0};
  scene.box.upper_m = {width_m, height_m};
  scene.walls = {fixed_wall("left", {1.0, 0.0}, 0.0), fixed_wall("right", {-1.0, 0.0}, -width_m),
                 fixed_wall("bottom", {0.0, 1.0}, 0.0), fixed_wall("top", {0.0, -1.0}, -height_m)};
  return scene;
}

// What the force loop works on: checked before timing and reported beside the throughput.
struct PackingCensus {
  std::size_t mechanical_contacts = 0; // sphere-sphere and sphere-wall overlaps, bonds not counted
  std::size_t coulomb_range_pairs = 0; // charged spheres of different rods closer than the range
  std::size_t neighbour_pairs = 0;     // pairs in the run's Verlet list (range + skin)
};

// The Coulombian pairs are counted geometrically with the pH 4 range (R), also for the variants
// that switch the force off, so every variant reports the same packing.
inline PackingCensus census(const System<2>& system) {
  const Particles<2>& p = system.particles();
  NeighbourSearchSettings within_range;
  within_range.interaction_range_m = thesis_table_3_1(ph4_coulomb_stiffness_n_m, 0.0).coulomb.range_m;
  NeighbourList<2> list;
  build_neighbour_list(system.state().box, p, within_range, list);
  PackingCensus c;
  for (std::size_t i = 0; i + 1 < list.first.size(); ++i) {
    for (std::uint32_t k = list.first[i]; k < list.first[i + 1]; ++k) {
      if (p.charge[i] != 0 && p.charge[list.partner[k]] != 0) ++c.coulomb_range_pairs;
    }
  }
  c.mechanical_contacts = system.mechanical_contact_count();
  c.neighbour_pairs = system.neighbours().pair_count();
  return c;
}

} // namespace dem_bench
