#pragma once
// From a travel time to shear-wave velocity and small-strain stiffness, and the quality
// checks a bender-element result needs (thesis eq. 2.7, 2.8; Leong et al. 2005). SI units.
#include <span>

namespace benderlab::signal {

// Vs = L / t (eq. 2.7); throws std::invalid_argument unless L > 0 and t > 0.
double shear_wave_velocity(double travel_length_m, double travel_time_s);
// G0 = rho Vs^2 (eq. 2.8).
double small_strain_shear_modulus(double density_kg_m3, double vs_m_s);

// L / lambda with lambda = Vs / f. Below 2 the near field dominates the received wave; below
// 3.33 (Leong et al. 2005) the first arrival is not reliable.
double travel_length_over_wavelength(double travel_length_m, double vs_m_s, double frequency_hz);
inline constexpr double near_field_unusable_ratio = 2.0;
inline constexpr double near_field_reliable_ratio = 3.33;

// Median of the values (mean of the middle two for an even count); throws when empty.
double median(std::span<const double> values);

// Repeated shots: the mean and the max-min spread in percent of the mean (the thesis reports
// < 1.5 % for triplicate measurements).
struct RepeatSpread {
  double mean;
  double spread_percent;
};
RepeatSpread repeat_spread(std::span<const double> values);

} // namespace benderlab::signal
