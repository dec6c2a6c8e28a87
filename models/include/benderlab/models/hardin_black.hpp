#pragma once
// Hardin & Black (1968-1969) empirical G0 of clay, as the thesis uses it (eq. 4.7):
//   G0 = 1230 (2.97 - e)^2 / (1 + e) (sigma')^0.5 OCR^k     with G0 and sigma' in psi.
// The thesis takes sigma' as the vertical effective stress (the original uses the mean one).
// Here both are in Pa: with psi = 6894.757293168 Pa (1 lbf/in^2),
//   G0[Pa] = psi * 1230 F(e) OCR^k sqrt(sigma'[Pa] / psi) = 1230 F(e) OCR^k sqrt(psi * sigma'[Pa]).

namespace benderlab::models {

inline constexpr double pascals_per_psi = 6894.757293168;

struct HardinBlackState {
  double void_ratio = 0.0;              // 0 < e < 2.97, where (2.97 - e)^2 decreases with e
  double effective_stress_pa = 0.0;     // sigma' >= 0
  double overconsolidation_ratio = 1.0; // OCR >= 1 (1 on virgin loading)
  double ocr_exponent = 0.0;            // k in [0, 0.5], rising with plasticity index
};

double hardin_black_g0_pa(const HardinBlackState& state); // eq. 4.7 in SI

} // namespace benderlab::models
