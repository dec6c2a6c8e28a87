#pragma once
// Small scenes shared by the DEM tests.
#include "benderlab/dem/collision.hpp"
#include "benderlab/dem/system.hpp"

namespace dem_test {

using namespace benderlab::dem;

// Thesis Table 3.1 spheres (R 0.5 um, 2605 kg/m^3) with only the normal spring-dashpot.
inline InteractionParameters table_3_1_normal_only() {
  InteractionParameters p;
  p.sphere_contact.normal_stiffness_n_m = 1e3;
  p.sphere_contact.normal_damping_kg_s = 5.7e-8;
  p.wall_contact = p.sphere_contact;
  return p;
}

inline constexpr double table_radius_m = 0.5e-6;
inline constexpr double table_density = 2605.0;

// Two spheres on the x axis, a gap apart (surface to surface), approaching each other at `speed`.
template <int D>
SceneState<D> head_on_pair(const InteractionParameters& p, double gap_m, double speed_m_s,
                           std::int8_t charge_a = 0, std::int8_t charge_b = 0) {
  SceneState<D> s;
  s.parameters = p;
  SphereSpec<D> a;
  a.radius_m = table_radius_m;
  a.density_kg_m3 = table_density;
  a.charge = charge_a;
  SphereSpec<D> b = a;
  b.charge = charge_b;
  a.position_m[0] = -(table_radius_m + 0.5 * gap_m);
  b.position_m[0] = table_radius_m + 0.5 * gap_m;
  a.velocity_m_s[0] = 0.5 * speed_m_s;
  b.velocity_m_s[0] = -0.5 * speed_m_s;
  s.particles.add(a);
  s.particles.add(b);
  return s;
}

template <int D> double overlap_of_pair(const System<D>& system) {
  const auto& p = system.particles();
  return p.radius[0] + p.radius[1] - (p.position[0] - p.position[1]).norm();
}

} // namespace dem_test
