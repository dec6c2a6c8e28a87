#include "benderlab/models/unsaturated_cases.hpp"

namespace benderlab::models {

namespace {

constexpr double kpa = 1e3;      // kPa in Pa
constexpr double per_kpa = 1e-3; // 1/kPa in 1/Pa

// Shared by the four soils, so that only the property each pair contrasts differs: the thesis
// specimen's porosity (Table 2.1) saturated at zero suction, a residual saturation of 0.1, the
// cell pressure of the tests, and the SC kn0 of Table 2.4 on the 0.1 mm radius of §2.4.
constexpr double porosity = 0.33;
constexpr double theta_saturated = porosity;
constexpr double theta_residual = 0.1 * porosity;

UnsaturatedSoil soil(const RetentionModel& retention, double meniscus_stress_pa) {
  const MicroscaleG0Model g0{Packing::simple_cubic, 0.1e-3, 99503.6e3, meniscus_stress_pa,
                             10.0 * kpa};
  return {retention, porosity, g0};
}

// Main wetting curve of the same shape as the drying one at half its suctions, saturated at
// zero suction (s* = 0).
RetentionModel shifted_pair(double alpha_drying_per_kpa, double n) {
  RetentionModel r;
  r.drying = {alpha_drying_per_kpa * per_kpa, n};
  r.wetting = {2.0 * alpha_drying_per_kpa * per_kpa, n};
  r.wetting_shift_pa = 0.0;
  r.theta_residual = theta_residual;
  r.theta_saturated = theta_saturated;
  return r;
}

constexpr double thesis_meniscus_stress_pa = 22.7 * kpa; // Table 2.4

RetentionModel c_and_d_retention() { return shifted_pair(0.1, 5.0); }

} // namespace

DiscussionCase soil_a() {
  // Desaturates between about 1 and 15 kPa, all below sigma_i^m: reversal at 20 kPa.
  return {"A", "coarse soil, narrow retention curves (thesis Table 2.3)",
          soil(thesis_table_2_3(theta_residual, theta_saturated), thesis_meniscus_stress_pa),
          20.0 * kpa};
}

DiscussionCase soil_b() {
  // Desaturates between about 10 and 300 kPa, mostly above sigma_i^m.
  return {"B", "soil with fines, wide retention curves",
          soil(shifted_pair(0.03, 3.0), thesis_meniscus_stress_pa), 300.0 * kpa};
}

DiscussionCase soil_c() {
  // Desaturates between about 4 and 30 kPa: below sigma_i^m = 30 kPa.
  return {"C", "loose soil with fines: sigma_i^m = 30 kPa", soil(c_and_d_retention(), 30.0 * kpa),
          30.0 * kpa};
}

DiscussionCase soil_d() {
  // The same curves as C: mostly above sigma_i^m = 5 kPa.
  return {"D", "dense coarse soil: sigma_i^m = 5 kPa, retention curves of C",
          soil(c_and_d_retention(), 5.0 * kpa), 30.0 * kpa};
}

} // namespace benderlab::models
