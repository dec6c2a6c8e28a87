#pragma once
// The per-sphere passes of velocity Verlet (System::step): the first half kick with the drift, and
// the second half kick, over a range of spheres. Written as scalar code on local copies: with
// Eigen's vector types the stores may alias any memory, so every constant and array pointer was
// loaded again for each sphere and vectors went through the stack to reach their lanes (about 100
// instructions per sphere for the first pass, against about 40 here). Same arithmetic, same order,
// so the results are unchanged.
#include "benderlab/dem/box.hpp"
#include "benderlab/dem/geometry.hpp"
#include "benderlab/dem/neighbour_list.hpp"

#include <algorithm>
#include <cstdint>

namespace benderlab::dem {

template <int D> struct VerletArrays {
  Vec<D>* velocity;
  Vec<D>* position;
  Spin<D>* spin;
  const Vec<D>* force;
  const Spin<D>* torque;
  const double* inverse_mass;
  const double* inverse_inertia;
  const Vec<D>* reference_position; // positions at the last neighbour-list rebuild
};

struct DriftOutcome {
  double largest_drift_sq_m2; // the largest squared drift since the rebuild, starting from the given one
  std::int64_t first_bad;     // the lowest index that moved more than the step limit or is not finite
};

template <int D> inline void half_kick_spin(Spin<D>& spin, double factor, const Spin<D>& torque) {
  if constexpr (D == 2) {
    spin += factor * torque;
  } else {
    for (int a = 0; a < 3; ++a) spin[a] += factor * torque[a];
  }
}

// Spheres [first, end): v += dt/2 F/m, omega += dt/2 T/I, x += dt v (wrapped into the box on
// periodic axes); a move with |dt v|^2 above step_limit_sq (or NaN) marks the sphere bad.
template <int D>
DriftOutcome kick_and_drift_range(VerletArrays<D> s, std::int64_t first, std::int64_t end, double dt,
                                  double step_limit_sq, Box<D> box, DriftOutcome outcome) {
  const double half = 0.5 * dt;
  const BoxWrap<D> wrap(box);
  const MinimumImage<D> image(box);
  for (std::int64_t k = first; k < end; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double kick = half * s.inverse_mass[i];
    double move_sq = 0.0, drift_sq = 0.0;
    for (int a = 0; a < D; ++a) {
      const double v = s.velocity[i][a] + kick * s.force[i][a];
      s.velocity[i][a] = v;
      const double move = dt * v;
      move_sq += move * move;
      const double x = wrap.along(a, s.position[i][a] + move);
      s.position[i][a] = x;
      const double d = image.along(a, x - s.reference_position[i][a]);
      drift_sq += d * d;
    }
    half_kick_spin<D>(s.spin[i], half * s.inverse_inertia[i], s.torque[i]);
    if (!(move_sq <= step_limit_sq)) outcome.first_bad = std::min(outcome.first_bad, k);
    outcome.largest_drift_sq_m2 = std::max(outcome.largest_drift_sq_m2, drift_sq);
  }
  return outcome;
}

// Spheres [first, end): v += dt/2 F/m, omega += dt/2 T/I.
template <int D> void half_kick_range(VerletArrays<D> s, std::int64_t first, std::int64_t end, double dt) {
  const double half = 0.5 * dt;
  for (std::int64_t k = first; k < end; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double kick = half * s.inverse_mass[i];
    for (int a = 0; a < D; ++a) s.velocity[i][a] += kick * s.force[i][a];
    half_kick_spin<D>(s.spin[i], half * s.inverse_inertia[i], s.torque[i]);
  }
}

} // namespace benderlab::dem
