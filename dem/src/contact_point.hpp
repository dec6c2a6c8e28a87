#pragma once
// Where and how fast two bodies touch. The contact point lies in the middle of the overlap for
// two spheres and on the plane for a wall.
#include "contact_law.hpp"

namespace benderlab::dem {

// separation = x_i - x_j (minimum image), distance = |separation| > 0.
template <int D>
inline ContactPoint<D> sphere_contact_point(const Vec<D>& separation, double distance, double radius_i,
                                            double radius_j, const Vec<D>& velocity_i,
                                            const Vec<D>& velocity_j, const Spin<D>& spin_i,
                                            const Spin<D>& spin_j) {
  ContactPoint<D> c;
  c.normal = separation / distance;
  c.overlap_m = radius_i + radius_j - distance;
  c.branch_i = -(radius_i - 0.5 * c.overlap_m) * c.normal;
  c.branch_j = (radius_j - 0.5 * c.overlap_m) * c.normal;
  c.velocity_m_s = velocity_i + cross(spin_i, c.branch_i) - velocity_j - cross(spin_j, c.branch_j);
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
  c.branch_i = -gap * normal;
  c.branch_j = Vec<D>::Zero();
  c.velocity_m_s = velocity + cross(spin, c.branch_i) - wall_speed_m_s * normal;
  c.relative_spin = spin;
  c.effective_radius_m = radius;
  return c;
}

} // namespace benderlab::dem
