#include "benderlab/models/hardin_black.hpp"

#include "invalid_input.hpp"

#include <cmath>

namespace benderlab::models {

double hardin_black_g0_pa(const HardinBlackState& s) {
  constexpr const char* equation = "Hardin & Black (eq. 4.7)";
  // Beyond e = 2.97 the void-ratio function would grow again with e: outside the correlation.
  if (!(s.void_ratio > 0.0 && s.void_ratio < 2.97))
    throw_invalid_input(equation, ": void ratio e = ", s.void_ratio, " must be in (0, 2.97)");
  if (!(s.effective_stress_pa >= 0.0) || !std::isfinite(s.effective_stress_pa))
    throw_invalid_input(equation, ": effective stress ", s.effective_stress_pa,
                        " Pa must be finite and >= 0");
  if (!(s.overconsolidation_ratio >= 1.0) || !std::isfinite(s.overconsolidation_ratio))
    throw_invalid_input(equation, ": OCR = ", s.overconsolidation_ratio,
                        " must be finite and >= 1");
  if (!(s.ocr_exponent >= 0.0 && s.ocr_exponent <= 0.5))
    throw_invalid_input(equation, ": OCR exponent k = ", s.ocr_exponent, " must be in [0, 0.5]");
  const double void_ratio_function = std::pow(2.97 - s.void_ratio, 2) / (1.0 + s.void_ratio);
  return 1230.0 * void_ratio_function * std::sqrt(pascals_per_psi * s.effective_stress_pa) *
         std::pow(s.overconsolidation_ratio, s.ocr_exponent);
}

} // namespace benderlab::models
