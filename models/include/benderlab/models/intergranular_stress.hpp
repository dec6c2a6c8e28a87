#pragma once
// Intergranular stress of an unsaturated packing of equal spheres (Boso et al. 2005, thesis
// eq. 2.9): the pore space splits into a bulk-water region, where the intergranular stress is
// the suction (sigma_i^b = s), and a region of menisci alone, where it is a constant sigma_i^m.
// Each contributes in proportion to its share of the degree of saturation above the residual one.
// SI units: stresses and suction in Pa; degrees of saturation as fractions.

namespace benderlab::models {

struct MeniscusRegion {
  double residual_degree_of_saturation = 0.0; // S_rm in [0, 1): the menisci alone
  double meniscus_stress_pa = 0.0;            // sigma_i^m >= 0
};

// (Sr - Srm) / (1 - Srm): the bulk-water share of the water, 1 saturated, 0 at residual.
// Throws std::invalid_argument for Sr outside [Srm, 1] or Srm outside [0, 1).
double bulk_water_fraction(const MeniscusRegion& menisci, double degree_of_saturation);

// sigma_i = sigma + s (Sr - Srm)/(1 - Srm) + sigma_i^m [1 - (Sr - Srm)/(1 - Srm)]   (eq. 2.9)
// with sigma the net stress (sigma - u_a, the cell pressure in the thesis' tests). Suction may be
// negative (positive pore-water pressure) at Sr = 1, which gives Terzaghi's sigma - u_w.
double intergranular_stress(const MeniscusRegion& menisci, double net_stress_pa, double suction_pa,
                            double degree_of_saturation);

} // namespace benderlab::models
