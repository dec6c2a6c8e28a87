#include "benderlab/waves/chain_dispersion.hpp"

#include <cmath>
#include <numbers>

namespace benderlab::waves {

double angular_frequency(const Chain& c, double kappa) {
  return 2.0 * std::sqrt(c.stiffness_n_m / c.mass_kg) * std::abs(std::sin(kappa * c.spacing_m / 2.0));
}

double cutoff_frequency_hz(const Chain& c) {
  return std::sqrt(c.stiffness_n_m / c.mass_kg) / std::numbers::pi;
}

double long_wave_speed(const Chain& c) { return c.spacing_m * std::sqrt(c.stiffness_n_m / c.mass_kg); }

double phase_speed(const Chain& c, double kappa) { return angular_frequency(c, kappa) / kappa; }

double group_speed(const Chain& c, double kappa) {
  return long_wave_speed(c) * std::cos(kappa * c.spacing_m / 2.0);
}

} // namespace benderlab::waves
