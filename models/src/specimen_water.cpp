#include "benderlab/models/specimen_water.hpp"

#include "invalid_input.hpp"

#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <new>
#include <numbers>

namespace benderlab::models {

namespace {

void check_positive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw_invalid_input("specimen: ", name, " = ", value, " must be finite and > 0");
}

void check_specimen(const Specimen& specimen) {
  check_positive(specimen.height_m, "height_m");
  check_positive(specimen.diameter_m, "diameter_m");
  check_positive(specimen.water_density_kg_per_m3, "water_density_kg_per_m3");
  check_positive(specimen.gravity_m_per_s2, "gravity_m_per_s2");
  if (!(specimen.porosity > 0.0 && specimen.porosity < 1.0))
    throw_invalid_input("specimen: porosity ", specimen.porosity, " must be in (0, 1)");
}

// The specimen cannot hold more water than its pores (theta_0 <= porosity, thesis eq. 2.3).
void check_fits_specimen(const Specimen& specimen, const RetentionModel& model) {
  check_specimen(specimen);
  if (model.theta_saturated > specimen.porosity)
    throw_invalid_input("specimen water (eq. 2.3-2.5): theta_0 = ", model.theta_saturated,
                        " exceeds the porosity ", specimen.porosity);
}

void check_reservoir_height(double reservoir_height_m, const char* what) {
  if (!std::isfinite(reservoir_height_m))
    throw_invalid_input("specimen water: ", what, " ", reservoir_height_m, " m must be finite");
}

void check_height_above_base(const Specimen& specimen, double z_m) {
  if (!(z_m >= 0.0 && z_m <= specimen.height_m))
    throw_invalid_input("specimen water: height above base ", z_m, " m must be in [0, ",
                        specimen.height_m, "] m");
}

void check_wetting_start(const WettingStart& start, double reservoir_height_m) {
  check_reservoir_height(start.end_of_drying_reservoir_height_m, "end-of-drying reservoir height");
  check_reservoir_height(reservoir_height_m, "reservoir height");
  if (start.slices == 0) throw_invalid_input("specimen water: wetting needs at least 1 slice");
  // Lowering the reservoir below its end-of-drying position would be drying again, which the
  // scanning wetting curves (eq. 2.5) do not describe.
  if (reservoir_height_m > start.end_of_drying_reservoir_height_m)
    throw_invalid_input("wetting (eq. 2.5): reservoir height ", reservoir_height_m,
                        " m exceeds the end-of-drying reservoir height ",
                        start.end_of_drying_reservoir_height_m,
                        " m: a wetting path only raises the water level");
}

double unchecked_suction_pa(const Specimen& specimen, double reservoir_height_m, double z_m) {
  return specimen.water_density_kg_per_m3 * specimen.gravity_m_per_s2 *
         (reservoir_height_m - (specimen.height_m - z_m));
}

double slice_thickness_m(const Specimen& specimen, const WettingStart& start) {
  return specimen.height_m / static_cast<double>(start.slices);
}

// Suction at the mid-height of slice k at the end of drying: the reversal suction of that
// slice's scanning curve. With suction linear in z it is also the slice's mean suction.
double slice_reversal_suction_pa(const Specimen& specimen, const WettingStart& start,
                                 std::size_t slice) {
  const double mid_height = (static_cast<double>(slice) + 0.5) * slice_thickness_m(specimen, start);
  return unchecked_suction_pa(specimen, start.end_of_drying_reservoir_height_m, mid_height);
}

// Composite 10-point Gauss-Legendre over [lo, hi] in equal panels. The retention
// integrands [1 + (alpha x)^n]^-m are analytic along the specimen, their nearest complex
// singularity (where (alpha x)^n = -1) lying sin(pi/n) / alpha (in suction) off the real axis; a
// panel no longer than that in suction keeps the rule's relative error near 1e-13 (and far below
// it for the gentle curves of thesis Table 2.3, which need one panel).
std::size_t panels_for(const VanGenuchten& curve, double suction_span_pa) {
  constexpr double most_panels = 1000.0;
  const double panels = suction_span_pa * curve.alpha_per_pa / std::sin(std::numbers::pi / curve.n);
  // Not above 1 also catches an invalid curve, which the retention function then reports.
  if (!(panels > 1.0)) return 1;
  return static_cast<std::size_t>(std::ceil(std::min(panels, most_panels)));
}

template <class Integrand>
double integrate(const Integrand& integrand, double lo, double hi, std::size_t panels) {
  constexpr std::size_t points = 10;
  static const gsl_integration_glfixed_table* const table =
      gsl_integration_glfixed_table_alloc(points);
  if (table == nullptr) throw std::bad_alloc();
  const double width = (hi - lo) / static_cast<double>(panels);
  double sum = 0.0;
  for (std::size_t panel = 0; panel < panels; ++panel) {
    const double start = lo + static_cast<double>(panel) * width;
    for (std::size_t i = 0; i < points; ++i) {
      double x = 0.0, weight = 0.0;
      gsl_integration_glfixed_point(start, start + width, i, &x, &weight, table);
      sum += weight * integrand(x);
    }
  }
  return sum;
}

double suction_span_pa(const Specimen& specimen, double thickness_m) {
  return specimen.water_density_kg_per_m3 * specimen.gravity_m_per_s2 * thickness_m;
}

} // namespace

double cross_section_area_m2(const Specimen& specimen) {
  check_specimen(specimen);
  return 0.25 * std::numbers::pi * specimen.diameter_m * specimen.diameter_m;
}

double total_volume_m3(const Specimen& specimen) {
  return cross_section_area_m2(specimen) * specimen.height_m;
}

double pore_volume_m3(const Specimen& specimen) {
  return specimen.porosity * total_volume_m3(specimen);
}

double suction_at_height_pa(const Specimen& specimen, double reservoir_height_m,
                            double height_above_base_m) {
  check_specimen(specimen);
  check_reservoir_height(reservoir_height_m, "reservoir height");
  check_height_above_base(specimen, height_above_base_m);
  return unchecked_suction_pa(specimen, reservoir_height_m, height_above_base_m);
}

double reservoir_height_for_average_suction_m(const Specimen& specimen, double average_suction_pa) {
  check_specimen(specimen);
  if (!std::isfinite(average_suction_pa))
    throw_invalid_input("specimen water: average suction ", average_suction_pa,
                        " Pa must be finite");
  return average_suction_pa / (specimen.water_density_kg_per_m3 * specimen.gravity_m_per_s2) +
         0.5 * specimen.height_m;
}

double drying_theta_at_height(const Specimen& specimen, const RetentionModel& model,
                              double reservoir_height_m, double height_above_base_m) {
  check_fits_specimen(specimen, model);
  return main_drying_theta(model,
                           suction_at_height_pa(specimen, reservoir_height_m, height_above_base_m));
}

double wetting_theta_at_height(const Specimen& specimen, const RetentionModel& model,
                               const WettingStart& start, double reservoir_height_m,
                               double height_above_base_m) {
  check_fits_specimen(specimen, model);
  check_wetting_start(start, reservoir_height_m);
  const double suction = suction_at_height_pa(specimen, reservoir_height_m, height_above_base_m);
  // A height on a slice boundary belongs to the slice above it (the top to the top slice).
  const auto slice =
      std::min(start.slices - 1,
               static_cast<std::size_t>(height_above_base_m / slice_thickness_m(specimen, start)));
  return scanning_wetting_theta(model, slice_reversal_suction_pa(specimen, start, slice), suction);
}

double drying_water_volume_m3(const Specimen& specimen, const RetentionModel& model,
                              double reservoir_height_m) {
  check_fits_specimen(specimen, model);
  check_reservoir_height(reservoir_height_m, "reservoir height");
  // Below the water level (suction <= 0) theta is theta_0 exactly; the kink there is kept out
  // of the quadrature. Above it, integrate over suction (dz = ds / (rho_w g)) in w = sqrt(s):
  // (alpha s)^n is not smooth at s = 0 for non-integer n, (alpha w^2)^n 2w is much smoother,
  // which takes the error from 1e-7 to 1e-12 when the water level is in or just under the
  // specimen (see docs/unsaturated-model.md).
  const double unit_weight = specimen.water_density_kg_per_m3 * specimen.gravity_m_per_s2;
  const double water_level_m =
      std::clamp(specimen.height_m - reservoir_height_m, 0.0, specimen.height_m);
  const double lowest_suction =
      std::max(0.0, unchecked_suction_pa(specimen, reservoir_height_m, 0.0));
  const double top_suction = unchecked_suction_pa(specimen, reservoir_height_m, specimen.height_m);
  // The substitution doubles the panels: ds = 2w dw stretches the curve's reach at the top.
  const std::size_t panels = 2 * panels_for(model.drying, top_suction - lowest_suction);
  const double above =
      top_suction <= 0.0
          ? 0.0
          : integrate([&](double w) { return main_drying_theta(model, w * w) * 2.0 * w; },
                      std::sqrt(lowest_suction), std::sqrt(top_suction), panels) /
                unit_weight;
  const double theta_below_water_level = main_drying_theta(model, 0.0); // theta_0; checks the model
  return cross_section_area_m2(specimen) * (theta_below_water_level * water_level_m + above);
}

double wetting_water_volume_m3(const Specimen& specimen, const RetentionModel& model,
                               const WettingStart& start, double reservoir_height_m) {
  check_fits_specimen(specimen, model);
  check_wetting_start(start, reservoir_height_m);
  const double thickness = slice_thickness_m(specimen, start);
  const std::size_t panels = panels_for(model.wetting, suction_span_pa(specimen, thickness));
  double integral = 0.0;
  for (std::size_t slice = 0; slice < start.slices; ++slice) {
    const double reversal = slice_reversal_suction_pa(specimen, start, slice);
    const double z_lo = static_cast<double>(slice) * thickness;
    integral += integrate(
        [&](double z) {
          return scanning_wetting_theta(model, reversal,
                                        unchecked_suction_pa(specimen, reservoir_height_m, z));
        },
        z_lo, z_lo + thickness, panels);
  }
  return cross_section_area_m2(specimen) * integral;
}

double average_degree_of_saturation(const Specimen& specimen, double water_volume_m3) {
  const double pores = pore_volume_m3(specimen);
  constexpr double rounding = 1e-12; // theta_0 = porosity must give Sr = 1, not an error
  if (!(water_volume_m3 >= 0.0 && water_volume_m3 <= pores * (1.0 + rounding)))
    throw_invalid_input("average degree of saturation: water volume ", water_volume_m3,
                        " m3 must be in [0, pore volume = ", pores, " m3]");
  return water_volume_m3 / pores;
}

} // namespace benderlab::models
