#include "verlet_passes.hpp"

#include "benderlab/dem/neighbour_list.hpp"
#include "contact_law.hpp"
#include "lanes.hpp"

#include <algorithm>

namespace benderlab::dem {
namespace {

template <int D> BENDERLAB_INLINE void half_kick_spin(Spin<D>& spin, double factor, const Spin<D>& torque) {
  if constexpr (D == 2) {
    spin += factor * torque;
  } else {
    for (int a = 0; a < 3; ++a) spin[a] += factor * torque[a];
  }
}

// |dt v|^2 of sphere i, summed axis by axis from 0.
template <int D> BENDERLAB_INLINE double squared_move(const Vec<D>& velocity, double dt) {
  double move_sq = 0.0;
  for (int a = 0; a < D; ++a) {
    const double move = dt * velocity[a];
    move_sq += move * move;
  }
  return move_sq;
}

// One sphere of kick_and_drift_range: its squared move this step and drift since the rebuild.
struct SphereDrift {
  double move_sq;
  double drift_sq;
};
template <int D>
BENDERLAB_INLINE SphereDrift kick_and_drift_sphere(const VerletArrays<D>& s, std::size_t i, double dt, double half,
                                                   const BoxWrap<D>& wrap, const MinimumImage<D>& image) {
  const double kick = half * s.inverse_mass[i];
  SphereDrift out{0.0, 0.0};
  for (int a = 0; a < D; ++a) {
    const double v = s.velocity[i][a] + kick * s.force[i][a];
    s.velocity[i][a] = v;
    const double move = dt * v;
    out.move_sq += move * move;
    const double x = wrap.along(a, s.position[i][a] + move);
    s.position[i][a] = x;
    const double d = image.along(a, x - s.reference_position[i][a]);
    out.drift_sq += d * d;
  }
  half_kick_spin<D>(s.spin[i], half * s.inverse_inertia[i], s.torque[i]);
  return out;
}

template <int D> BENDERLAB_INLINE void half_kick_sphere(const VerletArrays<D>& s, std::size_t i, double half) {
  const double kick = half * s.inverse_mass[i];
  for (int a = 0; a < D; ++a) s.velocity[i][a] += kick * s.force[i][a];
  half_kick_spin<D>(s.spin[i], half * s.inverse_inertia[i], s.torque[i]);
}

// The first index in [first, end) whose move is above the limit (or NaN), or end.
template <int D>
std::int64_t first_bad_move(const VerletArrays<D>& s, std::int64_t first, std::int64_t end, double dt,
                            double step_limit_sq) {
  for (std::int64_t k = first; k < end; ++k) {
    if (!(squared_move<D>(s.velocity[static_cast<std::size_t>(k)], dt) <= step_limit_sq)) return k;
  }
  return end;
}

// The passes without a branch on the data: the largest drift is a running max, and a bad move only
// raises a flag; the rare flagged range is searched again for its first bad sphere.
template <int D>
BENDERLAB_INLINE DriftOutcome kick_and_drift_loop(VerletArrays<D> s, std::int64_t first, std::int64_t end,
                                                  double dt, double step_limit_sq, const Box<D>& box,
                                                  DriftOutcome outcome) {
  const double half = 0.5 * dt;
  const BoxWrap<D> wrap(box);
  const MinimumImage<D> image(box);
  bool bad = false;
  std::int64_t k = first;
  if constexpr (D == 2) {
    Lanes largest = filled<Lanes>(outcome.largest_drift_sq_m2);
    LaneMask any_bad{};
    for (; k + lane_count <= end; k += lane_count) {
      const auto i = static_cast<std::size_t>(k);
      const Lanes kick = half * load_lanes(s.inverse_mass, i);
      const LaneVec2 v = load_lanes(s.velocity, i) + kick * load_lanes(s.force, i);
      store_lanes(v, s.velocity, i);
      const LaneVec2 move = dt * v;
      LaneVec2 x = load_lanes(s.position, i) + move;
      x = {wrap.along(0, x.x), wrap.along(1, x.z)};
      store_lanes(x, s.position, i);
      const LaneVec2 from = load_lanes(s.reference_position, i);
      const LaneVec2 drift{image.along(0, x.x - from.x), image.along(1, x.z - from.z)};
      const Lanes spin = load_lanes(s.spin, i) + (half * load_lanes(s.inverse_inertia, i)) * load_lanes(s.torque, i);
      store_lanes(spin, s.spin, i);
      any_bad |= ~(move.squaredNorm() <= step_limit_sq);
      const Lanes drift_sq = drift.squaredNorm();
      largest = largest < drift_sq ? drift_sq : largest; // std::max(largest, drift_sq), lane by lane
    }
    bad = any(any_bad);
    for (int lane = 0; lane < lane_count; ++lane) {
      outcome.largest_drift_sq_m2 = std::max(outcome.largest_drift_sq_m2, largest[lane]);
    }
  }
  for (; k < end; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const SphereDrift sphere = kick_and_drift_sphere<D>(s, i, dt, half, wrap, image);
    bad |= !(sphere.move_sq <= step_limit_sq);
    outcome.largest_drift_sq_m2 = std::max(outcome.largest_drift_sq_m2, sphere.drift_sq);
  }
  if (bad) outcome.first_bad = std::min(outcome.first_bad, first_bad_move<D>(s, first, end, dt, step_limit_sq));
  return outcome;
}

template <int D>
BENDERLAB_INLINE void half_kick_loop(VerletArrays<D> s, std::int64_t first, std::int64_t end, double dt) {
  const double half = 0.5 * dt;
  std::int64_t k = first;
  if constexpr (D == 2) {
    for (; k + lane_count <= end; k += lane_count) {
      const auto i = static_cast<std::size_t>(k);
      const Lanes kick = half * load_lanes(s.inverse_mass, i);
      store_lanes(load_lanes(s.velocity, i) + kick * load_lanes(s.force, i), s.velocity, i);
      const Lanes spin = load_lanes(s.spin, i) + (half * load_lanes(s.inverse_inertia, i)) * load_lanes(s.torque, i);
      store_lanes(spin, s.spin, i);
    }
  }
  for (; k < end; ++k) half_kick_sphere<D>(s, static_cast<std::size_t>(k), half);
}

#ifdef BENDERLAB_LANES_AVX2
BENDERLAB_LANES_AVX2 DriftOutcome kick_and_drift_avx2(VerletArrays<2> s, std::int64_t first, std::int64_t end,
                                                      double dt, double step_limit_sq, const Box<2>& box,
                                                      DriftOutcome outcome) {
  return kick_and_drift_loop<2>(s, first, end, dt, step_limit_sq, box, outcome);
}
BENDERLAB_LANES_AVX2 void half_kick_avx2(VerletArrays<2> s, std::int64_t first, std::int64_t end, double dt) {
  half_kick_loop<2>(s, first, end, dt);
}
#endif

} // namespace

template <int D>
DriftOutcome kick_and_drift_range(VerletArrays<D> s, std::int64_t first, std::int64_t end, double dt,
                                  double step_limit_sq, const Box<D>& box, DriftOutcome outcome) {
#ifdef BENDERLAB_LANES_AVX2
  if constexpr (D == 2) {
    if (cpu_has_avx2()) return kick_and_drift_avx2(s, first, end, dt, step_limit_sq, box, outcome);
  }
#endif
  return kick_and_drift_loop<D>(s, first, end, dt, step_limit_sq, box, outcome);
}

template <int D> void half_kick_range(VerletArrays<D> s, std::int64_t first, std::int64_t end, double dt) {
#ifdef BENDERLAB_LANES_AVX2
  if constexpr (D == 2) {
    if (cpu_has_avx2()) return half_kick_avx2(s, first, end, dt);
  }
#endif
  half_kick_loop<D>(s, first, end, dt);
}

template DriftOutcome kick_and_drift_range(VerletArrays<2>, std::int64_t, std::int64_t, double, double, const Box<2>&,
                                           DriftOutcome);
template DriftOutcome kick_and_drift_range(VerletArrays<3>, std::int64_t, std::int64_t, double, double, const Box<3>&,
                                           DriftOutcome);
template void half_kick_range(VerletArrays<2>, std::int64_t, std::int64_t, double);
template void half_kick_range(VerletArrays<3>, std::int64_t, std::int64_t, double);

} // namespace benderlab::dem
