#pragma once
// The mechanical contact law (thesis eq. 3.1, 3.2, 3.5), shared by sphere-sphere contacts, bonds and
// sphere-wall contacts. Tangential and rolling parts are compile-time switches so that a scene that
// does not use them runs none of their code.
//
// Normal:     f_n = kn delta - gamma_n v_n (v_n > 0 separating); the spheres may pull during the
//             last instants of a damped contact, which is what makes the restitution analytic.
// Tangential: spring xi on the tangential slip (history), f_t = -kt xi - gamma_t v_t, capped at
//             mu max(f_n, 0); when sliding, xi is set back to the length that gives the capped force.
// Rolling:    the same on the rolling displacement, rate v_ro = -R_eff (omega_i - omega_j) x n; the
//             pair of torques -/+ R_eff n x f_ro does work f_ro . v_ro, so the spring stores energy
//             exactly like the tangential one.
// Extra normal forces (the Coulombian term, the bond pull) add to f_n but never to the caps: as in
// MercuryDPM, attraction does not raise the friction limit.
#include "benderlab/dem/contact_features.hpp"
#include "benderlab/dem/geometry.hpp"
#include "benderlab/dem/interaction_parameters.hpp"
#include "lanes.hpp"

#include <algorithm>
#include <cmath>

namespace benderlab::dem {

// The values a law evaluation works on: one contact (double, Eigen vectors), or four bonds side by
// side (lanes.hpp).
template <int D> struct OneContact {
  using Real = double;
  using Vector = Vec<D>;
  using Turn = Spin<D>;
  static Turn zero_turn() { return zero_spin<D>(); }
};
struct BondLanes {
  using Real = Lanes;
  using Vector = LaneVec2;
  using Turn = Lanes;
  static Turn zero_turn() { return Lanes{}; }
};

template <typename K> struct ContactPointOf {
  typename K::Vector normal;  // unit, from the partner towards sphere i
  typename K::Real overlap_m; // > 0
  // Distances from the centres to the contact point: it lies at -lever_i n from i and at
  // +lever_j n from the partner, so a force f there turns i by -lever_i n x f and the partner
  // (receiving -f) by -lever_j n x f.
  typename K::Real lever_i_m;
  typename K::Real lever_j_m;
  typename K::Vector velocity_m_s; // of i relative to the partner, at the contact point
  typename K::Turn relative_spin;  // omega_i - omega_partner
  typename K::Real effective_radius_m;
};
template <int D> using ContactPoint = ContactPointOf<OneContact<D>>;

template <typename K> struct ContactResponseOf {
  typename K::Vector force_on_i;
  typename K::Turn torque_on_i;
  typename K::Turn torque_on_j;
};
template <int D> using ContactResponse = ContactResponseOf<OneContact<D>>;

// The law is the inner loop of every force kernel: always inlined, since GCC's unit-wide inlining
// budget otherwise leaves it a call in some kernels (the bond kernel spent 20 % more instructions).
#define BENDERLAB_INLINE [[gnu::always_inline]] inline

// Removes the normal part of a history spring, so it lies in the current tangent plane.
template <typename V> BENDERLAB_INLINE void project_on_tangent_plane(V& spring, const V& normal) {
  spring -= spring.dot(normal) * normal;
}

// Advances a capped spring-dashpot by one step and returns its force (lane by lane: a lane that
// is not capped keeps its force times 1 and its spring).
template <typename V, typename R>
BENDERLAB_INLINE V capped_spring(V& spring, const V& rate, const V& normal, double stiffness, double damping,
                                 const R& cap, double dt) {
  project_on_tangent_plane(spring, normal);
  spring += rate * dt;
  V force = -stiffness * spring - damping * rate;
  const R size_sq = force.squaredNorm();
  const auto capped = size_sq > cap * cap;
  if (any(capped)) {
    force *= choose(capped, R(cap / square_root(size_sq)), filled<R>(1.0));
    spring = choose(capped, V(-(force + damping * rate) / stiffness), spring);
  }
  return force;
}

template <bool Tangential, bool Rolling, typename K>
BENDERLAB_INLINE ContactResponseOf<K> contact_response(const ContactPointOf<K>& c, const ContactParameters& p,
                                                      double extra_normal_force_n, double dt,
                                                      typename K::Vector* tangential_spring,
                                                      typename K::Vector* rolling_spring) {
  using R = typename K::Real;
  using V = typename K::Vector;
  using T = typename K::Turn;
  const R normal_speed = c.velocity_m_s.dot(c.normal);
  const R mechanical = p.normal_stiffness_n_m * c.overlap_m - p.normal_damping_kg_s * normal_speed;
  ContactResponseOf<K> r{R(mechanical + extra_normal_force_n) * c.normal, K::zero_turn(), K::zero_turn()};
  const R support = at_least_zero(mechanical);
  if constexpr (Tangential) {
    const V slip_rate = c.velocity_m_s - normal_speed * c.normal;
    const V ft = capped_spring(*tangential_spring, slip_rate, c.normal, p.tangential_stiffness_n_m,
                               p.tangential_damping_kg_s, R(p.friction_coefficient * support), dt);
    r.force_on_i += ft;
    const T turn = torque_of(c.normal, ft);
    r.torque_on_i -= c.lever_i_m * turn;
    r.torque_on_j -= c.lever_j_m * turn;
  }
  if constexpr (Rolling) {
    const V rolling_rate = -c.effective_radius_m * cross(c.relative_spin, c.normal);
    const V fr = capped_spring(*rolling_spring, rolling_rate, c.normal, p.rolling_stiffness_n_m,
                               p.rolling_damping_kg_s, R(p.rolling_friction_coefficient * support), dt);
    const T moment = c.effective_radius_m * torque_of(c.normal, fr);
    r.torque_on_i -= moment;
    r.torque_on_j += moment;
  }
  return r;
}

// The same law with its parts chosen at run time, for walls and measurements, which are a small
// share of the work. A spring pointer may be null when its part is off.
template <int D>
inline ContactResponse<D> contact_response_for(const ContactFeatures& f, const ContactPoint<D>& c,
                                               const ContactParameters& p, double extra_normal_force_n, double dt,
                                               Vec<D>* tangential_spring, Vec<D>* rolling_spring) {
  if (f.tangential) {
    return f.rolling ? contact_response<true, true>(c, p, extra_normal_force_n, dt, tangential_spring, rolling_spring)
                     : contact_response<true, false>(c, p, extra_normal_force_n, dt, tangential_spring, rolling_spring);
  }
  return f.rolling ? contact_response<false, true>(c, p, extra_normal_force_n, dt, tangential_spring, rolling_spring)
                   : contact_response<false, false>(c, p, extra_normal_force_n, dt, tangential_spring, rolling_spring);
}

// The Coulombian ramp (eq. 3.4): magnitude kCoul * clamp(delta + delta*, 0, delta*), signed by the
// product of the charges (+1 like charges: repulsive, -1 unlike: attractive).
// One pair (double) or four (Lanes).
template <typename R>
BENDERLAB_INLINE R coulomb_force(const R& overlap_m, const R& charge_product, double stiffness_n_m, double range_m) {
  const R ramp = clamped(R(overlap_m + range_m), 0.0, range_m);
  return charge_product * stiffness_n_m * ramp;
}

// Its potential, zero below -delta*, so that coulomb_force = dU/d(delta) = -dU/d(distance).
inline double coulomb_energy(double overlap_m, double charge_product, double stiffness_n_m,
                             double range_m) {
  const double ramp = std::clamp(overlap_m + range_m, 0.0, range_m);
  const double beyond = std::max(overlap_m, 0.0);
  return charge_product * stiffness_n_m * (0.5 * ramp * ramp + range_m * beyond);
}

} // namespace benderlab::dem
