#pragma once
// Water held by the Chapter 2 specimen standing on a hanging water column (thesis §2.2-2.3.1,
// Figure 2.5): suction varies hydrostatically over the height, so the measured water volume is
// the retention function integrated over the specimen, not its value at one suction.
//
// Heights z are measured up from the base of the specimen (0 <= z <= height). The "reservoir
// height" H is the thesis' distance between the top of the specimen and the water level in the
// reservoir, positive when the water level is below the top, so that
//   s(z) = rho_w g (H - (height - z)):  s(top) = rho_w g H, s(base) = rho_w g (H - height).
// SI units: m, m3, Pa, kg/m3, m/s2.
#include "benderlab/models/water_retention.hpp"

#include <cstddef>

namespace benderlab::models {

// Defaults: thesis Table 2.1 (height 12.5 cm, diameter 10 cm, porosity 0.33) and water.
struct Specimen {
  double height_m = 0.125;
  double diameter_m = 0.10;
  double porosity = 0.33;
  double water_density_kg_per_m3 = 1000.0;
  double gravity_m_per_s2 = 9.81;
};

double cross_section_area_m2(const Specimen& specimen);
double total_volume_m3(const Specimen& specimen);
double pore_volume_m3(const Specimen& specimen);

// Hydrostatic suction at height z for a reservoir height (see above).
double suction_at_height_pa(const Specimen& specimen, double reservoir_height_m,
                            double height_above_base_m);

// The reservoir height whose mid-height suction (the specimen's average suction, suction being
// linear in z) is the given one; the inverse of suction_at_height_pa at z = height / 2.
double reservoir_height_for_average_suction_m(const Specimen& specimen, double average_suction_pa);

// Where a wetting path starts: the reservoir height at the end of drying (the reversal), and the
// number of horizontal slices of equal thickness, each on the scanning wetting curve (eq. 2.5)
// whose reversal suction is the suction at the slice's mid-height at the end of drying
// (thesis: 4 slices, Figure 2.5).
struct WettingStart {
  double end_of_drying_reservoir_height_m = 0.0;
  std::size_t slices = 4;
};

// Volumetric water content at height z: on the main drying curve (eq. 2.3), or on wetting from
// `start` to a reservoir height no greater than the end-of-drying one (eq. 2.5, 2.6).
double drying_theta_at_height(const Specimen& specimen, const RetentionModel& model,
                              double reservoir_height_m, double height_above_base_m);
double wetting_theta_at_height(const Specimen& specimen, const RetentionModel& model,
                               const WettingStart& start, double reservoir_height_m,
                               double height_above_base_m);

// Water volume held by the specimen: area x integral of theta over the height. Composite
// 10-point Gauss-Legendre on every smooth piece (each wetting slice; on drying the part above the
// water level, the part below holding theta_0 exactly), in panels no longer than the curve's
// analytic reach sin(pi/n) / alpha in suction: relative error below 2e-12, 1e-14 for Table 2.3 (see
// docs/unsaturated-model.md).
double drying_water_volume_m3(const Specimen& specimen, const RetentionModel& model,
                              double reservoir_height_m);
double wetting_water_volume_m3(const Specimen& specimen, const RetentionModel& model,
                               const WettingStart& start, double reservoir_height_m);

// Average degree of saturation: water volume / pore volume.
double average_degree_of_saturation(const Specimen& specimen, double water_volume_m3);

} // namespace benderlab::models
