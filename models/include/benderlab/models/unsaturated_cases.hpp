#pragma once
// The four idealised soils of thesis §2.6, as data for the microscale G0 model:
//   A, B (§2.6.1, Figure 2.14): same kn0 and sigma_i^m, narrow (A, coarse) vs wide (B, with
//        fines) retention curves reaching the same residual saturation;
//   C, D (§2.6.2, Figure 2.15): same retention curves and kn0, sigma_i^m = 30 kPa (C) vs
//        5 kPa (D).
// The thesis prints only the sigma_i^m of C and D; every other number is chosen here to
// reproduce what its text says of the figures (docs/g0-models.md lists them and why):
// A and C stiffer on wetting with G0 monotonic in suction, B and D stiffer on drying with G0
// non-monotonic. SI units: Pa, m.
#include "benderlab/models/g0_prediction.hpp"

#include <string_view>

namespace benderlab::models {

struct DiscussionCase {
  std::string_view name; // "A" .. "D"
  std::string_view description;
  UnsaturatedSoil soil;
  double reversal_suction_pa = 0.0; // the drying path runs from 0 to here, then wets back to 0
};

DiscussionCase soil_a(); // narrow retention curves: thesis Table 2.3
DiscussionCase soil_b(); // wide retention curves, same kn0 and sigma_i^m as A
DiscussionCase soil_c(); // sigma_i^m = 30 kPa
DiscussionCase soil_d(); // sigma_i^m = 5 kPa, retention curves of C

} // namespace benderlab::models
