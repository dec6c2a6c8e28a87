#pragma once
// Where and how fast two bodies touch. The contact point lies in the middle of the overlap for
// two spheres and on the plane for a wall.
#include "contact_law.hpp"

namespace benderlab::dem {

// separation = x_i - x_j (minimum image), distance = |separation| > 0.
template <int D>
BENDERLAB_INLINE ContactPoint<D> sphere_contact_point(const Vec<D>& separation, double distance, double radius_i,
                                            double radius_j, const Vec<D>& velocity_i,
                                            const Vec<D>& velocity_j, const Spin<D>& spin_i,
                                            const Spin<D>& spin_j) {
  ContactPoint<D> c;
  c.normal = separation * (1.0 / distance);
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
