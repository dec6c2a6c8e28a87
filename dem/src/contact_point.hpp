#pragma once
// Where and how fast two bodies touch. The contact point lies in the middle of the overlap for
// two spheres and on the plane for a wall.
#include "contact_law.hpp"

namespace benderlab::dem {

// separation = x_i - x_j (minimum image), distance = |separation| > 0; one contact or four bonds.
template <typename K>
BENDERLAB_INLINE ContactPointOf<K> sphere_contact_point(const typename K::Vector& separation,
                                                      const typename K::Real& distance,
                                                      const typename K::Real& radius_i,
                                                      const typename K::Real& radius_j,
                                                      const typename K::Vector& velocity_i,
                                                      const typename K::Vector& velocity_j,
                                                      const typename K::Turn& spin_i, const typename K::Turn& spin_j) {
  ContactPointOf<K> c;
  c.normal = separation * typename K::Real(1.0 / distance);
  c.overlap_m = radius_i + radius_j - distance;
  c.lever_i_m = radius_i - 0.5 * c.overlap_m;
  c.lever_j_m = radius_j - 0.5 * c.overlap_m;
  // v_i + w_i x (-lever_i n) - v_j - w_j x (lever_j n)
  c.velocity_m_s = velocity_i - velocity_j - cross(c.lever_i_m * spin_i + c.lever_j_m * spin_j, c.normal);
  c.relative_spin = spin_i - spin_j;
  c.effective_radius_m = radius_i * radius_j / (radius_i + radius_j);
  return c;
}

// gap = n.x - offset of the sphere centre; the wall moves along n at wall_speed.
template <int D>
inline ContactPoint<D> wall_contact_point(const Vec<D>& normal, double gap, double radius,
                                          const Vec<D>& velocity, const Spin<D>& spin,
                                          double wall_speed_m_s) {
  ContactPoint<D> c;
  c.normal = normal;
  c.overlap_m = radius - gap;
  c.lever_i_m = gap;
  c.lever_j_m = 0.0;
  c.velocity_m_s = velocity - gap * cross(spin, normal) - wall_speed_m_s * normal;
  c.relative_spin = spin;
  c.effective_radius_m = radius;
  return c;
}

} // namespace benderlab::dem
