#include "benderlab/models/fisher_meniscus.hpp"

#include "invalid_input.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <memory>
#include <new>
#include <numbers>

namespace benderlab::models {

namespace {

void check_pair(const SpherePair& pair, const char* equation) {
  if (!(pair.surface_tension_n_per_m > 0.0) || !std::isfinite(pair.surface_tension_n_per_m))
    throw_invalid_input(equation, ": surface tension ", pair.surface_tension_n_per_m,
                        " N/m must be finite and > 0");
  if (!(pair.radius_m > 0.0) || !std::isfinite(pair.radius_m))
    throw_invalid_input(equation, ": particle radius ", pair.radius_m, " m must be finite and > 0");
}

void check_angle(double filling_angle_rad, const char* equation) {
  if (!(filling_angle_rad > 0.0 && filling_angle_rad < 0.5 * std::numbers::pi))
    throw_invalid_input(equation, ": filling angle ", filling_angle_rad,
                        " rad must be in (0, pi/2)");
}

// Eq. 2.11 with 1/cos t - 1 = 2 sin^2(t/2) / cos t and 1 + tan t - 1/cos t =
// (sin t - 2 sin^2(t/2)) / cos t, which keep full precision at small angles (large suction),
// where 1/cos t - 1 as printed cancels to zero.
double unchecked_suction_pa(const SpherePair& pair, double t) {
  const double half_versine = 2.0 * std::pow(std::sin(0.5 * t), 2);
  const double dimensionless_curvature =
      std::cos(t) * (1.0 / half_versine - 1.0 / (std::sin(t) - half_versine));
  return pair.surface_tension_n_per_m * dimensionless_curvature / pair.radius_m;
}

struct SuctionResidual {
  const SpherePair* pair;
  double target_pa;
};

double suction_residual(double t, void* params) {
  const auto* r = static_cast<const SuctionResidual*>(params);
  return unchecked_suction_pa(*r->pair, t) - r->target_pa;
}

} // namespace

double zero_suction_filling_angle_rad() { return 2.0 * std::atan(0.5); }

double fisher_suction_pa(const SpherePair& pair, double filling_angle_rad) {
  constexpr const char* equation = "Fisher meniscus suction (eq. 2.11)";
  check_pair(pair, equation);
  check_angle(filling_angle_rad, equation);
  return unchecked_suction_pa(pair, filling_angle_rad);
}

double fisher_meniscus_stress_pa(const SpherePair& pair, double filling_angle_rad) {
  constexpr const char* equation = "Fisher meniscus stress (eq. 2.10)";
  check_pair(pair, equation);
  check_angle(filling_angle_rad, equation);
  const double r = pair.radius_m;
  const double force_n = 2.0 * std::numbers::pi * r * pair.surface_tension_n_per_m /
                         (1.0 + std::tan(0.5 * filling_angle_rad));
  return force_n / (std::numbers::pi * r * r);
}

double fisher_filling_angle_rad(const SpherePair& pair, double suction_pa) {
  constexpr const char* equation = "Fisher filling angle (eq. 2.11)";
  check_pair(pair, equation);
  if (!(suction_pa >= 0.0) || !std::isfinite(suction_pa))
    throw_invalid_input(equation, ": suction ", suction_pa,
                        " Pa must be finite and >= 0 (a pendular meniscus holds no positive "
                        "water pressure)");
  SuctionResidual residual{&pair, suction_pa};
  const double upper = zero_suction_filling_angle_rad();
  if (suction_residual(upper, &residual) >= 0.0) return upper;
  // s ~ 2T/(r t^2) as t -> 0, so halving the angle soon overshoots any finite suction.
  double lower = 0.5 * upper;
  while (suction_residual(lower, &residual) <= 0.0) lower *= 0.5;

  const std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> solver(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
  if (!solver) throw std::bad_alloc();
  gsl_function function{&suction_residual, &residual};
  // The bracket has a sign change and the function is finite on it, so GSL reports no error.
  gsl_root_fsolver_set(solver.get(), &function, lower, upper);
  constexpr int max_iterations = 200;
  for (int i = 0; i < max_iterations; ++i) {
    gsl_root_fsolver_iterate(solver.get());
    const double lo = gsl_root_fsolver_x_lower(solver.get());
    const double hi = gsl_root_fsolver_x_upper(solver.get());
    if (gsl_root_test_interval(lo, hi, 0.0, 1e-13) == GSL_SUCCESS) break;
  }
  return gsl_root_fsolver_root(solver.get());
}

double fisher_meniscus_stress_at_suction_pa(const SpherePair& pair, double suction_pa) {
  return fisher_meniscus_stress_pa(pair, fisher_filling_angle_rad(pair, suction_pa));
}

} // namespace benderlab::models
