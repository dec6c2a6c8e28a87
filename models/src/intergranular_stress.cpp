#include "benderlab/models/intergranular_stress.hpp"

#include "invalid_input.hpp"

#include <cmath>

namespace benderlab::models {

double bulk_water_fraction(const MeniscusRegion& menisci, double degree_of_saturation) {
  const double srm = menisci.residual_degree_of_saturation;
  if (!(srm >= 0.0 && srm < 1.0))
    throw_invalid_input("intergranular stress (eq. 2.9): residual degree of saturation Srm = ", srm,
                        " must be in [0, 1)");
  if (!(degree_of_saturation >= srm && degree_of_saturation <= 1.0))
    throw_invalid_input("intergranular stress (eq. 2.9): degree of saturation Sr = ",
                        degree_of_saturation, " must be in [Srm, 1] = [", srm, ", 1]");
  return (degree_of_saturation - srm) / (1.0 - srm);
}

double intergranular_stress(const MeniscusRegion& menisci, double net_stress_pa, double suction_pa,
                            double degree_of_saturation) {
  if (!std::isfinite(net_stress_pa))
    throw_invalid_input("intergranular stress (eq. 2.9): net stress ", net_stress_pa,
                        " Pa must be finite");
  if (!std::isfinite(suction_pa))
    throw_invalid_input("intergranular stress (eq. 2.9): suction ", suction_pa,
                        " Pa must be finite");
  if (!(menisci.meniscus_stress_pa >= 0.0) || !std::isfinite(menisci.meniscus_stress_pa))
    throw_invalid_input("intergranular stress (eq. 2.9): meniscus stress sigma_i^m = ",
                        menisci.meniscus_stress_pa, " Pa must be finite and >= 0");
  const double bulk = bulk_water_fraction(menisci, degree_of_saturation);
  const double bulk_water_stress = suction_pa; // sigma_i^b = s (thesis §2.4)
  return net_stress_pa + bulk_water_stress * bulk + menisci.meniscus_stress_pa * (1.0 - bulk);
}

} // namespace benderlab::models
