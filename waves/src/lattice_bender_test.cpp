#include "benderlab/waves/lattice_bender_test.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace benderlab::waves {

LatticeBenderPlan plan_lattice_bender_test(LatticeSettings settings, double l_over_lambda) {
  if (!(l_over_lambda > 0.0)) throw std::invalid_argument("lattice bender test: L/lambda must be > 0");
  constexpr int rows = 160, last = 120;
  settings.rows = rows;
  const ShearWaveModel model = shear_wave_model(settings); // refuses the chain
  LatticeBenderPlan plan{build_lattice(settings), {}, 0.0, long_wave_shear_speed(model), acoustic_cutoff_hz(model), 0.0};
  const double h = plan.lattice.row_spacing_m;
  plan.travel_length_m = last * h;
  const double area_per_sphere = plan.lattice.spacing_m * h;
  plan.density_kg_m3 = model.mass_kg / (area_per_sphere * 2.0 * settings.radius_m);

  BenderTestSettings& test = plan.test;
  test.pulse.frequency_hz = l_over_lambda * plan.theory_vs_m_s / plan.travel_length_m;
  const double wavelength = plan.theory_vs_m_s / test.pulse.frequency_hz;
  test.pulse.amplitude_m = 1e-6 * wavelength / (2.0 * std::numbers::pi);
  test.transmitter = plan.lattice.rows.front();
  for (int r : {30, 60, 90, last}) {
    test.receivers.push_back({r == last ? std::string("output") : "row_" + std::to_string(r),
                              plan.lattice.rows[static_cast<std::size_t>(r)]});
  }
  test.force_wall = 0;
  // The echo from the top wall (row 159) is back at row 120 after 198 rows of travel; the pulse's
  // tail passes row 120 at 120 rows plus one wavelength (<= 30 rows for L/lambda >= 4).
  test.duration_s = 170.0 * h / plan.theory_vs_m_s;
  return plan;
}

} // namespace benderlab::waves
