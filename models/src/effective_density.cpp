#include "benderlab/models/effective_density.hpp"

#include "invalid_input.hpp"

#include <cmath>

namespace benderlab::models {

double effective_density_factor(double vertical_effective_stress_pa, double permittivity) {
  constexpr const char* equation = "effective density factor (eq. 4.11)";
  if (!(vertical_effective_stress_pa >= 0.0) || !std::isfinite(vertical_effective_stress_pa))
    throw_invalid_input(equation, ": vertical effective stress ", vertical_effective_stress_pa,
                        " Pa must be finite and >= 0");
  if (!(permittivity >= 1.0) || !std::isfinite(permittivity))
    throw_invalid_input(equation, ": dielectric permittivity ", permittivity,
                        " must be finite and >= 1 (vacuum)");
  const double x = permittivity - 1.0;
  const double quadratic = -0.0001789 * x * x + 0.0247672 * x + 1.0;
  if (!(quadratic > 0.0))
    throw_invalid_input(equation, ": dielectric permittivity ", permittivity,
                        " makes the denominator ", quadratic, " <= 0");
  const double stress_kpa = vertical_effective_stress_pa * 1e-3; // eq. 4.11 is written in kPa
  const double low_stress_share = std::pow(25.0, -0.01 * stress_kpa);
  return low_stress_share + (1.0 - low_stress_share) / quadratic;
}

double corrected_g0_pa(double bulk_density_kg_per_m3, double shear_wave_velocity_m_per_s,
                       double vertical_effective_stress_pa, double permittivity) {
  if (!(bulk_density_kg_per_m3 > 0.0) || !std::isfinite(bulk_density_kg_per_m3))
    throw_invalid_input("corrected G0 (eq. 4.9): bulk density ", bulk_density_kg_per_m3,
                        " kg/m3 must be finite and > 0");
  if (!(shear_wave_velocity_m_per_s >= 0.0) || !std::isfinite(shear_wave_velocity_m_per_s))
    throw_invalid_input("corrected G0 (eq. 4.9): shear-wave velocity ", shear_wave_velocity_m_per_s,
                        " m/s must be finite and >= 0");
  const double effective_density =
      effective_density_factor(vertical_effective_stress_pa, permittivity) *
      bulk_density_kg_per_m3; // eq. 4.8
  return effective_density * shear_wave_velocity_m_per_s * shear_wave_velocity_m_per_s;
}

} // namespace benderlab::models
