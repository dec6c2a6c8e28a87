#pragma once
// Vectors of the two kinds of run. Pseudo-2-D runs (D = 2) keep sphere centres in the x-z plane and
// rotate about y only, so a position is (x, z) and an angular velocity is the scalar omega_y.
// 3-D runs (D = 3) use (x, y, z) and a full angular-velocity vector. The helpers below give the
// cross products both kinds need, so the contact law is written once for both.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <type_traits>

namespace benderlab::dem {

template <int D> using Vec = Eigen::Matrix<double, D, 1>;

// Angular velocity, torque and rotation: omega_y in pseudo-2-D, a vector in 3-D.
template <int D> using Spin = std::conditional_t<D == 2, double, Vec<3>>;

// omega x r.  In (x, z) with omega along y: omega e_y x (r_x e_x + r_z e_z) = omega (r_z, -r_x).
inline Vec<2> cross(double omega_y, const Vec<2>& r) { return {omega_y * r.y(), -omega_y * r.x()}; }
inline Vec<3> cross(const Vec<3>& omega, const Vec<3>& r) { return omega.cross(r); }

// r x f, the torque of force f applied at branch r: (r x f)_y = r_z f_x - r_x f_z in (x, z).
inline double torque_of(const Vec<2>& r, const Vec<2>& f) { return r.y() * f.x() - r.x() * f.y(); }
inline Vec<3> torque_of(const Vec<3>& r, const Vec<3>& f) { return r.cross(f); }

template <int D> Spin<D> zero_spin() {
  if constexpr (D == 2) {
    return 0.0;
  } else {
    return Vec<3>::Zero();
  }
}

inline double squared_norm(double s) { return s * s; }
inline double squared_norm(const Vec<3>& s) { return s.squaredNorm(); }

} // namespace benderlab::dem
