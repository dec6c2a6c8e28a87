#include "benderlab/signal/stiffness.hpp"

#include "pick_support.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace benderlab::signal {

double shear_wave_velocity(double travel_length_m, double travel_time_s) {
  if (!(travel_length_m > 0.0) || !std::isfinite(travel_length_m))
    throw std::invalid_argument("travel length must be > 0 m, got " +
                                std::to_string(travel_length_m));
  if (!(travel_time_s > 0.0) || !std::isfinite(travel_time_s))
    throw std::invalid_argument("travel time must be > 0 s, got " + std::to_string(travel_time_s));
  return travel_length_m / travel_time_s;
}

double small_strain_shear_modulus(double density_kg_m3, double vs_m_s) {
  if (!(density_kg_m3 > 0.0) || !std::isfinite(density_kg_m3))
    throw std::invalid_argument("density must be > 0 kg/m3, got " + std::to_string(density_kg_m3));
  return density_kg_m3 * vs_m_s * vs_m_s;
}

double travel_length_over_wavelength(double travel_length_m, double vs_m_s, double frequency_hz) {
  return travel_length_m * frequency_hz / vs_m_s;
}

double median(std::span<const double> values) {
  if (values.empty()) throw std::invalid_argument("median of no values");
  std::vector<double> copy(values.begin(), values.end());
  return detail::median_in_place(copy);
}

RepeatSpread repeat_spread(std::span<const double> values) {
  if (values.empty()) throw std::invalid_argument("spread of no values");
  double sum = 0.0;
  for (double x : values) sum += x;
  const double mean = sum / static_cast<double>(values.size());
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  return {mean, 100.0 * (*hi - *lo) / std::abs(mean)};
}

} // namespace benderlab::signal
