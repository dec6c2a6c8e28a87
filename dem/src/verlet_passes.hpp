#pragma once
// The per-sphere passes of velocity Verlet (System::step): the first half kick with the drift, and
// the second half kick, over a range of spheres. Written on local copies and plain arrays: with
// Eigen's vector types the stores may alias any memory, so every constant and array pointer was
// loaded again for each sphere. Pseudo-2-D runs take four spheres at a time (lanes.hpp), with
// the same arithmetic in the same order, so the results are those of one sphere at a time.
#include "benderlab/dem/box.hpp"
#include "benderlab/dem/geometry.hpp"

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

// Spheres [first, end): v += dt/2 F/m, omega += dt/2 T/I, x += dt v (wrapped into the box on
// periodic axes); a move with |dt v|^2 above step_limit_sq (or NaN) marks the sphere bad.
template <int D>
DriftOutcome kick_and_drift_range(VerletArrays<D> s, std::int64_t first, std::int64_t end, double dt,
                                  double step_limit_sq, const Box<D>& box, DriftOutcome outcome);

// Spheres [first, end): v += dt/2 F/m, omega += dt/2 T/I.
template <int D> void half_kick_range(VerletArrays<D> s, std::int64_t first, std::int64_t end, double dt);

} // namespace benderlab::dem
