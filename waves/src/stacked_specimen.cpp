#include "benderlab/waves/stacked_specimen.hpp"

#include "benderlab/dem/specimen.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <string>

namespace benderlab::waves {

dem::SceneState<2> stack_specimen(const dem::System<2>& specimen, int copies) {
  if (copies < 1) throw std::invalid_argument("stack_specimen: copies must be >= 1, got " + std::to_string(copies));
  dem::require_specimen_box(specimen);
  const dem::SceneState<2> one = specimen.state();
  const double height = dem::box_height_m(specimen);
  const auto n = static_cast<std::uint32_t>(one.particles.size());
  std::int32_t rods = 0;
  for (std::int32_t r : one.particles.rod) rods = std::max(rods, r + 1);
  const std::size_t bottom = dem::index_of(dem::BoxWall::bottom), top = dem::index_of(dem::BoxWall::top);

  dem::SceneState<2> column = one;
  column.particles = {};
  column.bonds.clear();
  column.bond_tangential_spring_m.clear();
  column.bond_rolling_spring_m.clear();
  column.pair_history.clear();
  column.wall_history.clear();
  for (int c = 0; c < copies; ++c) {
    const auto shift = static_cast<std::uint32_t>(c) * n;
    const dem::Vec<2> up(0.0, c * height);
    for (std::uint32_t i = 0; i < n; ++i) {
      const dem::Particles<2>& p = one.particles;
      dem::SphereSpec<2> s;
      s.position_m = p.position[i] + up;
      s.velocity_m_s = p.velocity[i];
      s.angular_velocity_rad_s = p.angular_velocity[i];
      s.radius_m = p.radius[i];
      s.density_kg_m3 = p.mass[i] / (4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i]);
      s.rod = p.rod[i] == dem::no_rod ? dem::no_rod : p.rod[i] + c * rods;
      s.charge = p.charge[i];
      column.particles.add(s);
    }
    for (const dem::Bond& b : one.bonds) column.bonds.push_back({b.first + shift, b.second + shift});
    column.bond_tangential_spring_m.insert(column.bond_tangential_spring_m.end(), one.bond_tangential_spring_m.begin(),
                                           one.bond_tangential_spring_m.end());
    column.bond_rolling_spring_m.insert(column.bond_rolling_spring_m.end(), one.bond_rolling_spring_m.begin(),
                                        one.bond_rolling_spring_m.end());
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

} // namespace benderlab::waves
