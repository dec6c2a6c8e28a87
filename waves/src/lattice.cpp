#include "benderlab/waves/lattice.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace benderlab::waves {
namespace {

void check(const LatticeSettings& s) {
  if (s.rows < 3) throw std::invalid_argument("lattice rows must be >= 3, got " + std::to_string(s.rows));
  if (s.kind != LatticeKind::chain && s.columns < 3)
    throw std::invalid_argument("lattice columns must be >= 3 (a periodic row), got " + std::to_string(s.columns));
  if (!(s.radius_m > 0.0) || !std::isfinite(s.radius_m))
    throw std::invalid_argument("lattice radius must be finite and > 0 m");
  if (!(s.overlap_m > 0.0) || !(s.overlap_m <= 0.1 * s.radius_m))
    throw std::invalid_argument("lattice overlap must be in (0, R/10] so contacts stay closed, got " +
                                std::to_string(s.overlap_m) + " m");
}

// The wall's overlap with the top row that balances the contacts below it: one contact straight
// down (square, chain) or two at 60 degrees (hexagonal, vertical part sqrt(3) kn delta).
double top_wall_overlap_m(const LatticeSettings& s) {
  return s.kind == LatticeKind::hexagonal ? std::sqrt(3.0) * s.overlap_m : s.overlap_m;
}

} // namespace

LatticeSettings clay_sphere_lattice(LatticeKind kind, int rows) {
  LatticeSettings s;
  s.kind = kind;
  s.rows = rows;
  s.columns = 4;
  s.contact.normal_stiffness_n_m = 1e3;
  s.contact.tangential_stiffness_n_m = 2.0 / 7.0 * 1e3;
  s.contact.friction_coefficient = 0.5;
  return s;
}

Lattice build_lattice(const LatticeSettings& s) {
  check(s);
  Lattice lattice;
  lattice.spacing_m = 2.0 * s.radius_m - s.overlap_m;
  const double a = lattice.spacing_m;
  lattice.row_spacing_m = s.kind == LatticeKind::hexagonal ? a * std::sqrt(3.0) / 2.0 : a;
  const int columns = s.kind == LatticeKind::chain ? 1 : s.columns;

  dem::SceneState<2>& state = lattice.state;
  state.parameters.sphere_contact = s.contact;
  state.parameters.wall_contact = s.contact;
  lattice.rows.resize(static_cast<std::size_t>(s.rows));
  // A quarter spacing from the periodic boundary keeps shifted rows inside [0, columns a).
  const double x0 = s.kind == LatticeKind::chain ? s.radius_m : 0.25 * a;
  for (int r = 0; r < s.rows; ++r) {
    const double shift = (s.kind == LatticeKind::hexagonal && r % 2 == 1) ? 0.5 * a : 0.0;
    for (int c = 0; c < columns; ++c) {
      dem::SphereSpec<2> sphere;
      sphere.position_m = {x0 + shift + c * a, s.radius_m + r * lattice.row_spacing_m};
      sphere.radius_m = s.radius_m;
      sphere.density_kg_m3 = s.density_kg_m3;
      lattice.rows[static_cast<std::size_t>(r)].push_back(static_cast<std::uint32_t>(state.particles.add(sphere)));
    }
  }
  const double top_centre = s.radius_m + (s.rows - 1) * lattice.row_spacing_m;
  const double wall_z = top_centre + s.radius_m - top_wall_overlap_m(s);
  // x: one period of `columns` spacings (the row closes on itself); z: from the bottom of row 0
  // to the wall. The chain is not periodic: a column of width 2R.
  state.box.lower_m = {0.0, 0.0};
  state.box.upper_m = {s.kind == LatticeKind::chain ? 2.0 * s.radius_m : columns * a, wall_z};
  state.box.periodic = {s.kind != LatticeKind::chain, false};
  dem::Wall<2> top;
  top.name = "top";
  top.normal = {0.0, -1.0};
  top.offset_m = -wall_z;
  state.walls.push_back(top);
  dem::validate(state.parameters);
  return lattice;
}

} // namespace benderlab::waves
