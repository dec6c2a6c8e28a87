// The virtual bender test on regular lattices against the analytic plane shear wave
// (docs/lattice-waves.md): Vs from the slope of arrival time against distance within 2 % of the
// long-wave speed for L/lambda >= 3.33 and a drive below 0.2 of the cut-off.
#include <catch2/catch.hpp>

#include "lattice_scenes.hpp"

#include "benderlab/waves/lattice_bender_test.hpp"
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

LatticeRun shear_pulse_through(LatticeKind kind) {
  const LatticeBenderPlan plan = plan_lattice_bender_test(test::clay_lattice(kind, 160));
  LatticeRun run;
  run.analytic_vs = plan.theory_vs_m_s;
  run.frequency_over_cutoff = plan.test.pulse.frequency_hz / plan.cutoff_frequency_hz;
  const VirtualShot shot = run_bender_test(plan.lattice.state, {}, plan.test);
  run.analysis = analyse_virtual_shot(shot, plan.test.receivers,
                                      virtual_analysis_settings(plan.density_kg_m3, plan.test.pulse.frequency_hz));
  // L / lambda at the last receiver, from the analytic speed.
  run.l_over_lambda = plan.travel_length_m * plan.test.pulse.frequency_hz / plan.theory_vs_m_s;
  return run;
}

void check_speeds(const LatticeRun& run) {
  INFO("analytic long-wave Vs " << run.analytic_vs << " m/s, f / f_cutoff " << run.frequency_over_cutoff);
  CHECK(run.frequency_over_cutoff < 0.2);
  CHECK(run.l_over_lambda >= 3.33);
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
