#include "benderlab/models/regular_packing.hpp"

#include <cmath>
#include <stdexcept>

namespace benderlab::models {

PackingCell packing_cell(Packing packing, double radius_m) {
  if (!(radius_m > 0.0)) throw std::invalid_argument("packing: particle radius must be > 0 m");
  const double l = 2.0 * radius_m;
  switch (packing) {
  case Packing::simple_cubic:
    // One particle per cube of side 2r with 6 contacts; C1212 = l^2 kt / V (eq. 2.21).
    return {std::pow(l, 3), l, 2.0, 2.0 / 7.0};
  case Packing::body_centred_cubic:
    // Two particles per cube of side 4r/sqrt(3), 8 contacts each; eq. 2.23 and 2.24.
    return {std::pow(4.0 * radius_m / std::sqrt(3.0), 3), l, 16.0, 88.0 / 63.0};
  }
  throw std::invalid_argument("packing: unknown packing");
}

double hertz_normal_stiffness(double kn0, double contact_force_n) {
  return 1.5 * std::cbrt(kn0 * kn0) * std::cbrt(contact_force_n);
}

double contact_force(Packing packing, double radius_m, double intergranular_stress_pa) {
  const PackingCell c = packing_cell(packing, radius_m);
  return intergranular_stress_pa * c.volume_m3 / (c.stress_factor * c.branch_length_m);
}

double packing_g0(Packing packing, double radius_m, double kn0, double intergranular_stress_pa) {
  const PackingCell c = packing_cell(packing, radius_m);
  const double kn =
      hertz_normal_stiffness(kn0, contact_force(packing, radius_m, intergranular_stress_pa));
  return c.stiffness_factor * c.branch_length_m * c.branch_length_m * kn / c.volume_m3;
}

double calibrate_kn0(Packing packing, double radius_m, double g0_sat_pa, double cell_pressure_pa) {
  // packing_g0 is proportional to kn0^(2/3): invert that power law exactly.
  const double g0_unit_kn0 = packing_g0(packing, radius_m, 1.0, cell_pressure_pa);
  return std::pow(g0_sat_pa / g0_unit_kn0, 1.5);
}

double calibrate_meniscus_stress(Packing packing, double radius_m, double kn0, double g0_res_pa,
                                 double cell_pressure_pa) {
  // packing_g0 is proportional to sigma_i^(1/3): invert that power law exactly.
  const double g0_unit_stress = packing_g0(packing, radius_m, kn0, 1.0);
  return std::pow(g0_res_pa / g0_unit_stress, 3.0) - cell_pressure_pa;
}

} // namespace benderlab::models
