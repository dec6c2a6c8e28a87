// The virtual bender test on regular lattices against the analytic plane shear wave
// (docs/lattice-waves.md): Vs from the slope of arrival time against distance within 2 % of the
// long-wave speed for L/lambda >= 3.33 and a drive below 0.2 of the cut-off.
#include <catch2/catch.hpp>

#include "lattice_scenes.hpp"

#include "benderlab/waves/lattice_theory.hpp"
#include "benderlab/waves/virtual_shot_analysis.hpp"

#include <cmath>
#include <map>

using namespace benderlab;
using namespace benderlab::waves;

namespace {

struct LatticeRun {
  double analytic_vs = 0.0;
  double frequency_over_cutoff = 0.0;
  double l_over_lambda = 0.0;
  VirtualShotAnalysis analysis;
};

// Receivers at rows 30, 60, 90, 120 of 160; the pulse's wavelength is a quarter of the distance to
// the last one, and the run stops before the wave reflected at the top wall comes back to it.
LatticeRun shear_pulse_through(LatticeKind kind) {
  const LatticeSettings settings = test::clay_lattice(kind, 160);
  const Lattice lattice = build_lattice(settings);
  const ShearWaveModel model = shear_wave_model(settings);
  LatticeRun run;
  run.analytic_vs = long_wave_shear_speed(model);
  const double far = 120 * lattice.row_spacing_m;
  run.l_over_lambda = 4.0;
  const double frequency = run.l_over_lambda * run.analytic_vs / far;
  run.frequency_over_cutoff = frequency / acoustic_cutoff_hz(model);

  BenderTestSettings test;
  test.pulse.frequency_hz = frequency;
  test.pulse.amplitude_m = 1e-6 * (run.analytic_vs / frequency) / (2.0 * M_PI); // strain ~1e-6
  test.transmitter = lattice.rows.front();
  test.receivers = test::row_receivers(lattice, {30, 60, 90, 120});
  test.duration_s = 170 * lattice.row_spacing_m / run.analytic_vs;
  const VirtualShot shot = run_bender_test(lattice.state, {}, test);
  const double density = 2605.0; // unused by the speeds
  run.analysis = analyse_virtual_shot(shot, test.receivers, virtual_analysis_settings(density, frequency));
  return run;
}

void check_speeds(const LatticeRun& run) {
  INFO("analytic long-wave Vs " << run.analytic_vs << " m/s, f / f_cutoff " << run.frequency_over_cutoff);
  CHECK(run.frequency_over_cutoff < 0.2);
  std::map<std::string, double> vs;
  for (const ArrivalFit& f : run.analysis.fits) {
    vs[f.method] = f.vs_m_s;
    UNSCOPED_INFO(f.method << ": " << f.vs_m_s << " m/s (" << 100.0 * (f.vs_m_s / run.analytic_vs - 1.0) << " %), points "
                  << f.distance_m.size());
  }
  for (const char* method : {"first_main_peak", "cross_correlation_global", "cross_spectrum_phase"}) {
    INFO(method);
    CHECK(vs.at(method) == Approx(run.analytic_vs).epsilon(0.02));
  }
}

} // namespace

TEST_CASE("virtual bender test on a square lattice with free rotation gives Vs = a sqrt(kt / 2m)", "[lattice]") {
  check_speeds(shear_pulse_through(LatticeKind::square));
}

TEST_CASE("virtual bender test on a hexagonal lattice gives Vs = a sqrt(3 (kn + kt) / 8m)", "[lattice]") {
  check_speeds(shear_pulse_through(LatticeKind::hexagonal));
}
