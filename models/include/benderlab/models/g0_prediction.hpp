#pragma once
// G0 of an unsaturated granular soil along drying and wetting paths (thesis §2.4-2.5): the water
// retention model gives the degree of saturation, eq. 2.9 the intergranular stress, and a
// regular packing (eq. 2.27, 2.28) the shear modulus. On a hanging water column the suction
// varies over the specimen height, so the thesis bounds G0 by evaluating the model at the
// suction of the specimen's bottom (its lower bound) and top (its upper bound) (§2.5.2).
// SI units: Pa, m, N/m^1.5.
#include "benderlab/models/regular_packing.hpp"
#include "benderlab/models/specimen_water.hpp"
#include "benderlab/models/water_retention.hpp"

#include <cstddef>
#include <vector>

namespace benderlab::models {

// The two parameters of the microscale model and the state they were calibrated for.
struct MicroscaleG0Model {
  Packing packing = Packing::simple_cubic;
  double radius_m = 0.0;           // equivalent radius, thesis: D50 / 2
  double kn0 = 0.0;                // N/m^1.5 (eq. 2.15)
  double meniscus_stress_pa = 0.0; // sigma_i^m (eq. 2.9)
  double net_stress_pa = 0.0;      // sigma - u_a: the cell pressure of the tests
};

// kn0 from G0 at saturation and sigma_i^m from G0 at residual saturation, both under the cell
// pressure (eq. 2.29-2.34, through calibrate_kn0 and calibrate_meniscus_stress).
MicroscaleG0Model calibrate_microscale_g0(Packing packing, double radius_m, double g0_sat_pa,
                                          double g0_res_pa, double cell_pressure_pa);

// A soil the model can follow along a hydraulic path.
struct UnsaturatedSoil {
  RetentionModel retention;
  double porosity = 0.0; // Sr = theta / porosity; Srm = theta_R / porosity
  MicroscaleG0Model g0;
};

struct HydraulicState {
  double suction_pa = 0.0;
  double degree_of_saturation = 0.0;
  double intergranular_stress_pa = 0.0; // eq. 2.9
  double g0_pa = 0.0;                   // eq. 2.27 / 2.28 at that stress
};

// G0 at one suction and degree of saturation (eq. 2.9 then 2.27 / 2.28). Throws if the
// intergranular stress is not positive (the packing carries no load).
HydraulicState microscale_state(const UnsaturatedSoil& soil, double suction_pa,
                                double degree_of_saturation);

// A point on the main drying curve from saturation (eq. 2.3).
HydraulicState drying_state(const UnsaturatedSoil& soil, double suction_pa);

// A point wetting on the scanning curve that leaves the main drying curve at its reversal
// suction (eq. 2.5, 2.6); suction <= reversal suction. A point whose reversal suction is <= 0
// never left saturation and stays at theta_0; below s* the wetting curves are at theta_0.
HydraulicState wetting_state(const UnsaturatedSoil& soil, double reversal_suction_pa,
                             double suction_pa);

// Drying from 0 to the reversal suction and wetting back, compared at the same suctions:
// intervals + 1 suctions evenly spaced over [0, reversal] (Figures 2.14b, 2.15b).
struct HysteresisPoint {
  double suction_pa = 0.0;
  HydraulicState drying;
  HydraulicState wetting;
};
std::vector<HysteresisPoint> hysteresis_loop(const UnsaturatedSoil& soil,
                                             double reversal_suction_pa, std::size_t intervals);

// Reservoir heights (specimen_water.hpp: distance from the specimen top down to the water level)
// of a drying path from saturation, non-decreasing, then of the wetting path that follows it,
// non-increasing and starting no higher than the last drying height.
struct ReservoirSchedule {
  std::vector<double> drying_heights_m;
  std::vector<double> wetting_heights_m;
};

enum class HydraulicPath { drying, wetting };

// One step of the schedule at reservoir height H on a specimen of height h: the model at the
// specimen's bottom (suction rho_w g (H - h), the thesis' lower bound) and top (suction
// rho_w g H, its upper bound), each point following its own curve (Figure 2.13b-c: wetting from
// its own end-of-drying suction).
struct G0BoundsStep {
  HydraulicPath path = HydraulicPath::drying;
  double reservoir_height_m = 0.0;
  HydraulicState bottom; // lower bound
  HydraulicState top;    // upper bound
};

// The specimen supplies height, porosity and water unit weight (its diameter is not used).
std::vector<G0BoundsStep> predict_g0_bounds(const RetentionModel& retention,
                                            const Specimen& specimen, const MicroscaleG0Model& g0,
                                            const ReservoirSchedule& schedule);

} // namespace benderlab::models
