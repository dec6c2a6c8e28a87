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

#include <algorithm>
#include <cmath>

namespace benderlab::dem {

template <int D> struct ContactPoint {
  Vec<D> normal;            // unit, from the partner towards sphere i
  double overlap_m;         // > 0
  // Distances from the centres to the contact point: it lies at -lever_i n from i and at
  // +lever_j n from the partner, so a force f there turns i by -lever_i n x f and the partner
  // (receiving -f) by -lever_j n x f.
  double lever_i_m;
  double lever_j_m;
  Vec<D> velocity_m_s;      // of i relative to the partner, at the contact point
  Spin<D> relative_spin;    // omega_i - omega_partner
  double effective_radius_m;
};

template <int D> struct ContactResponse {
  Vec<D> force_on_i;
  Spin<D> torque_on_i;
  Spin<D> torque_on_j;
};

// The law is the inner loop of every force kernel: always inlined, since GCC's unit-wide inlining
// budget otherwise leaves it a call in some kernels (the bond kernel spent 20 % more instructions).
#define BENDERLAB_INLINE [[gnu::always_inline]] inline

// Removes the normal part of a history spring, so it lies in the current tangent plane.
template <int D> BENDERLAB_INLINE void project_on_tangent_plane(Vec<D>& spring, const Vec<D>& normal) {
  spring -= spring.dot(normal) * normal;
}

// Advances a capped spring-dashpot by one step and returns its force.
template <int D>
BENDERLAB_INLINE Vec<D> capped_spring(Vec<D>& spring, const Vec<D>& rate, const Vec<D>& normal, double stiffness,
                            double damping, double cap, double dt) {
  project_on_tangent_plane(spring, normal);
  spring += rate * dt;
  Vec<D> force = -stiffness * spring - damping * rate;
  const double size_sq = force.squaredNorm();
  if (size_sq > cap * cap) {
    force *= cap / std::sqrt(size_sq);
    spring = -(force + damping * rate) / stiffness;
  }
  return force;
}

template <int D, bool Tangential, bool Rolling>
BENDERLAB_INLINE ContactResponse<D> contact_response(const ContactPoint<D>& c, const ContactParameters& p,
                                           double extra_normal_force_n, double dt,
                                           Vec<D>* tangential_spring, Vec<D>* rolling_spring) {
  const double normal_speed = c.velocity_m_s.dot(c.normal);
  const double mechanical = p.normal_stiffness_n_m * c.overlap_m - p.normal_damping_kg_s * normal_speed;
  ContactResponse<D> r{(mechanical + extra_normal_force_n) * c.normal, zero_spin<D>(), zero_spin<D>()};
  const double support = std::max(mechanical, 0.0);
  if constexpr (Tangential) {
    const Vec<D> slip_rate = c.velocity_m_s - normal_speed * c.normal;
    const Vec<D> ft = capped_spring(*tangential_spring, slip_rate, c.normal, p.tangential_stiffness_n_m,
                                    p.tangential_damping_kg_s, p.friction_coefficient * support, dt);
    r.force_on_i += ft;
    const Spin<D> turn = torque_of(c.normal, ft);
    r.torque_on_i -= c.lever_i_m * turn;
    r.torque_on_j -= c.lever_j_m * turn;
  }
  if constexpr (Rolling) {
    const Vec<D> rolling_rate = -c.effective_radius_m * cross(c.relative_spin, c.normal);
    const Vec<D> fr = capped_spring(*rolling_spring, rolling_rate, c.normal, p.rolling_stiffness_n_m,
                                    p.rolling_damping_kg_s, p.rolling_friction_coefficient * support, dt);
    const Spin<D> moment = c.effective_radius_m * torque_of(c.normal, fr);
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
    return f.rolling ? contact_response<D, true, true>(c, p, extra_normal_force_n, dt, tangential_spring, rolling_spring)
                     : contact_response<D, true, false>(c, p, extra_normal_force_n, dt, tangential_spring, rolling_spring);
  }
  return f.rolling ? contact_response<D, false, true>(c, p, extra_normal_force_n, dt, tangential_spring, rolling_spring)
                   : contact_response<D, false, false>(c, p, extra_normal_force_n, dt, tangential_spring, rolling_spring);
}

// The Coulombian ramp (eq. 3.4): magnitude kCoul * clamp(delta + delta*, 0, delta*), signed by the
// product of the charges (+1 like charges: repulsive, -1 unlike: attractive).
BENDERLAB_INLINE double coulomb_force(double overlap_m, double charge_product, double stiffness_n_m,
                            double range_m) {
  const double ramp = std::clamp(overlap_m + range_m, 0.0, range_m);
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
