#include "benderlab/waves/stacked_specimen.hpp"

#include "benderlab/dem/rods.hpp"
#include "benderlab/dem/specimen.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace benderlab::waves {
namespace {

void require_copies(int copies, const std::string& what) {
  if (copies < 1) throw std::invalid_argument(what + ": copies must be >= 1, got " + std::to_string(copies));
}

std::int32_t rod_count(const dem::Particles<2>& p) {
  std::int32_t rods = 0;
  for (std::int32_t r : p.rod) rods = std::max(rods, r + 1);
  return rods;
}

// The scene with its box, walls and parameters but no sphere, bond or history.
dem::SceneState<2> without_spheres(const dem::SceneState<2>& one) {
  dem::SceneState<2> s = one;
  s.particles = {};
  s.bonds.clear();
  s.bond_tangential_spring_m.clear();
  s.bond_rolling_spring_m.clear();
  s.pair_history.clear();
  s.wall_history.clear();
  return s;
}

// Appends one copy of `one`'s spheres at `position` + `shift` (rods renumbered from `rod_offset`)
// and its bonds with their springs.
void add_copy(const dem::SceneState<2>& one, const std::vector<dem::Vec<2>>& position, const dem::Vec<2>& shift,
              std::int32_t rod_offset, dem::SceneState<2>& into) {
  const auto first = static_cast<std::uint32_t>(into.particles.size());
  const dem::Particles<2>& p = one.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    dem::SphereSpec<2> s;
    s.position_m = position[i] + shift;
    s.velocity_m_s = p.velocity[i];
    s.angular_velocity_rad_s = p.angular_velocity[i];
    s.radius_m = p.radius[i];
    s.density_kg_m3 = p.mass[i] / (4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i]);
    s.rod = p.rod[i] == dem::no_rod ? dem::no_rod : p.rod[i] + rod_offset;
    s.charge = p.charge[i];
    into.particles.add(s);
  }
  for (const dem::Bond& b : one.bonds) into.bonds.push_back({b.first + first, b.second + first});
  into.bond_tangential_spring_m.insert(into.bond_tangential_spring_m.end(), one.bond_tangential_spring_m.begin(),
                                      one.bond_tangential_spring_m.end());
  into.bond_rolling_spring_m.insert(into.bond_rolling_spring_m.end(), one.bond_rolling_spring_m.begin(),
                                    one.bond_rolling_spring_m.end());
}

} // namespace

dem::SceneState<2> stack_specimen(const dem::System<2>& specimen, int copies) {
  require_copies(copies, "stack_specimen");
  dem::require_specimen_box(specimen);
  const dem::SceneState<2> one = specimen.state();
  const double height = dem::box_height_m(specimen);
  const auto n = static_cast<std::uint32_t>(one.particles.size());
  const std::int32_t rods = rod_count(one.particles);
  const std::size_t bottom = dem::index_of(dem::BoxWall::bottom), top = dem::index_of(dem::BoxWall::top);

  dem::SceneState<2> column = without_spheres(one);
  for (int c = 0; c < copies; ++c) {
    const auto shift = static_cast<std::uint32_t>(c) * n;
    const dem::Vec<2> up(0.0, c * height);
    add_copy(one, one.particles.position, up, c * rods, column);
    for (dem::PairHistory<2> h : one.pair_history) {
      h.first += shift;
      h.second += shift;
      column.pair_history.push_back(h);
    }
    // The bottom wall keeps the first copy's contacts, the top wall the last copy's, the side
    // walls everybody's.
    for (dem::WallHistory<2> h : one.wall_history) {
      if ((h.wall == bottom && c != 0) || (h.wall == top && c != copies - 1)) continue;
      h.sphere += shift;
      column.wall_history.push_back(h);
    }
  }
  std::sort(column.wall_history.begin(), column.wall_history.end(),
            [](const auto& a, const auto& b) { return a.wall != b.wall ? a.wall < b.wall : a.sphere < b.sphere; });
  column.walls[top].offset_m -= (copies - 1) * height;
  column.box.upper_m.y() += (copies - 1) * height;
  column.forces_current = false;
  return column;
}

dem::SceneState<2> tile_specimen(const dem::System<2>& specimen, int copies) {
  require_copies(copies, "tile_specimen");
  dem::require_specimen_box(specimen);
  if (dem::has_side_walls(specimen))
    throw std::invalid_argument("tile_specimen: the specimen has side walls; make it laterally periodic first "
                                "(dem::make_laterally_periodic)");
  const dem::SceneState<2> one = specimen.state();
  if (copies == 1) return one;
  const double width = dem::box_width_m(specimen);
  const auto n = static_cast<std::uint32_t>(one.particles.size());
  const std::int32_t rods = rod_count(one.particles);
  // Each rod whole (it may straddle the seam), so that a copy's bonds stay inside the copy.
  const std::vector<dem::Vec<2>> whole = dem::unwrapped_rod_positions(one.box, one.particles);
  for (const dem::Bond& b : one.bonds) {
    // unwrapped_rod_positions follows a rod sphere by sphere in index order.
    if (std::abs(whole[b.first].x() - whole[b.second].x()) > 0.5 * width)
      throw std::invalid_argument("tile_specimen: the bond of spheres " + std::to_string(b.first) + " and " +
                                  std::to_string(b.second) + " spans half the period once its rod is taken whole: "
                                  "the spheres of a rod must follow each other in index order");
  }

  dem::SceneState<2> row = without_spheres(one);
  row.box.upper_m.x() = row.box.lower_m.x() + copies * width;
  for (int c = 0; c < copies; ++c) add_copy(one, whole, dem::Vec<2>(c * width, 0.0), c * rods, row);
  for (auto& x : row.particles.position) dem::wrap_into_box(row.box, x);
  // A pair touching across the seam joins a copy to its neighbour: partner j sits in the copy
  // `across` periods on, counted from where the minimum image puts it in the single specimen.
  for (int c = 0; c < copies; ++c) {
    for (dem::PairHistory<2> h : one.pair_history) {
      const double dx = whole[h.first].x() - whole[h.second].x();
      const auto across = static_cast<int>(std::lround(dx / width));
      const int partner_copy = ((c + across) % copies + copies) % copies;
      h.first += static_cast<std::uint32_t>(c) * n;
      h.second += static_cast<std::uint32_t>(partner_copy) * n;
      if (h.first > h.second) {
        // The history is kept by the lower index: seen from the other sphere the tangential
        // displacement changes sign; the rolling one, -R_eff (omega_i - omega_j) x n, does not.
        std::swap(h.first, h.second);
        h.tangential_spring_m = -h.tangential_spring_m;
      }
      row.pair_history.push_back(h);
    }
    for (dem::WallHistory<2> h : one.wall_history) {
      h.sphere += static_cast<std::uint32_t>(c) * n;
      row.wall_history.push_back(h);
    }
  }
  std::sort(row.pair_history.begin(), row.pair_history.end(),
            [](const auto& a, const auto& b) { return a.first != b.first ? a.first < b.first : a.second < b.second; });
  std::sort(row.wall_history.begin(), row.wall_history.end(),
            [](const auto& a, const auto& b) { return a.wall != b.wall ? a.wall < b.wall : a.sphere < b.sphere; });
  // Every sphere feels what its original feels, so the specimen's forces carry over, as from a
  // snapshot (computing them anew would load the springs by one more step), and each wall
  // carries all the copies.
  for (int c = 0; c < copies; ++c) {
    std::copy(one.particles.force.begin(), one.particles.force.end(), row.particles.force.begin() + c * n);
    std::copy(one.particles.torque.begin(), one.particles.torque.end(), row.particles.torque.begin() + c * n);
  }
  for (auto& wall : row.walls) wall.force_n *= copies;
  row.forces_current = one.forces_current;
  return row;
}

} // namespace benderlab::waves
