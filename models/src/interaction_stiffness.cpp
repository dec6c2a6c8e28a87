#include "benderlab/models/interaction_stiffness.hpp"

#include "invalid_input.hpp"

#include <cmath>
#include <numbers>

namespace benderlab::models {

namespace {

constexpr double log10_e_as_printed = 0.4343; // eq. 4.4, 4.5

void check_positive(double value, const char* what, const char* equation) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw_invalid_input(equation, ": ", what, " = ", value, " must be finite and > 0");
}

void check_non_negative(double value, const char* what, const char* equation) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw_invalid_input(equation, ": ", what, " = ", value, " must be finite and >= 0");
}

// E* r^0.5 / A, Pa/m^1.5: sigma^m = 4/3 C delta^1.5.
double hertz_coefficient(const HertzEdgeFaceContact& c, const char* equation) {
  check_positive(c.effective_modulus_pa, "E* [Pa]", equation);
  check_positive(c.sphere_radius_m, "sphere radius [m]", equation);
  check_positive(c.contact_area_m2, "contact area [m2]", equation);
  return c.effective_modulus_pa * std::sqrt(c.sphere_radius_m) / c.contact_area_m2;
}

void check_layer(const BoltDoubleLayer& l, const char* equation) {
  check_positive(l.temperature_k, "temperature [K]", equation);
  check_positive(l.concentration_mol_per_m3, "c0 [mol/m3]", equation);
  check_positive(l.beta_m_per_mol, "beta [m/mol]", equation);
  check_non_negative(l.x0_m, "x0 [m]", equation);
}

// 2 sqrt(beta c0), 1/m: twice the inverse Debye length of the Gouy layer (eq. 4.4, 4.5).
double bolt_rate_per_m(const BoltDoubleLayer& l) {
  return 2.0 * std::sqrt(l.beta_m_per_mol * l.concentration_mol_per_m3);
}

// The natural-log decay rate of sigma^ec with distance, 1/m.
double bolt_decay_per_m(const BoltDoubleLayer& l) {
  return log10_e_as_printed * std::numbers::ln10 * bolt_rate_per_m(l);
}

// R T c0, Pa: the van 't Hoff osmotic pressure scale of eq. 4.4, 4.5.
double rt_c0_pa(const BoltDoubleLayer& l) {
  return gas_constant_j_per_mol_k * l.temperature_k * l.concentration_mol_per_m3;
}

} // namespace

double hertz_interaction_stress_pa(const HertzEdgeFaceContact& contact, double indentation_m) {
  constexpr const char* equation = "Hertz edge-to-face stress (eq. 4.3)";
  const double c = hertz_coefficient(contact, equation);
  check_non_negative(indentation_m, "indentation [m]", equation);
  return 4.0 / 3.0 * c * std::pow(indentation_m, 1.5);
}

double hertz_interaction_stiffness_pa_per_m(const HertzEdgeFaceContact& contact,
                                            double indentation_m) {
  constexpr const char* equation = "Hertz edge-to-face stiffness (d/d delta of eq. 4.3)";
  const double c = hertz_coefficient(contact, equation);
  check_non_negative(indentation_m, "indentation [m]", equation);
  return 2.0 * c * std::sqrt(indentation_m);
}

double hertz_indentation_m(const HertzEdgeFaceContact& contact, double stress_pa) {
  constexpr const char* equation = "Hertz indentation (eq. 4.3 inverted)";
  const double c = hertz_coefficient(contact, equation);
  check_non_negative(stress_pa, "stress [Pa]", equation);
  return std::pow(0.75 * stress_pa / c, 2.0 / 3.0);
}

double bolt_repulsive_stress_pa(const BoltDoubleLayer& layer, double distance_m) {
  constexpr const char* equation = "Bolt double-layer repulsion (eq. 4.5)";
  check_layer(layer, equation);
  check_non_negative(distance_m, "distance [m]", equation);
  const double exponent = std::log10(64.0) + std::log10(rt_c0_pa(layer)) -
                          log10_e_as_printed * (distance_m + layer.x0_m) * bolt_rate_per_m(layer);
  return std::pow(10.0, exponent);
}

double bolt_repulsive_stiffness_pa_per_m(const BoltDoubleLayer& layer, double distance_m) {
  return bolt_decay_per_m(layer) * bolt_repulsive_stress_pa(layer, distance_m);
}

double bolt_distance_m(const BoltDoubleLayer& layer, double stress_pa) {
  constexpr const char* equation = "Bolt distance (eq. 4.4)";
  check_layer(layer, equation);
  check_positive(stress_pa, "repulsive stress [Pa]", equation);
  const double contact_stress = bolt_repulsive_stress_pa(layer, 0.0);
  if (stress_pa > contact_stress)
    throw_invalid_input(equation, ": repulsive stress ", stress_pa, " Pa exceeds ", contact_stress,
                        " Pa, its value at zero distance");
  return (std::log10(64.0) - std::log10(stress_pa / rt_c0_pa(layer))) /
             (log10_e_as_printed * bolt_rate_per_m(layer)) -
         layer.x0_m;
}

double hertz_stiffness_at_stress_pa_per_m(const HertzEdgeFaceContact& contact, double stress_pa) {
  return hertz_interaction_stiffness_pa_per_m(contact, hertz_indentation_m(contact, stress_pa));
}

double bolt_stiffness_at_stress_pa_per_m(const BoltDoubleLayer& layer, double stress_pa) {
  return bolt_repulsive_stiffness_pa_per_m(layer, bolt_distance_m(layer, stress_pa));
}

double stiffness_crossover_stress_pa(const HertzEdgeFaceContact& contact,
                                     const BoltDoubleLayer& layer) {
  constexpr const char* equation = "stiffness crossover (eq. 4.3, 4.5)";
  const double c = hertz_coefficient(contact, equation);
  check_layer(layer, equation);
  // 2 C (3 sigma / (4 C))^(1/3) = kappa sigma  <=>  sigma^2 = 6 C^2 / kappa^3.
  return c * std::sqrt(6.0 / std::pow(bolt_decay_per_m(layer), 3));
}

} // namespace benderlab::models
