// A 1-D chain driven longitudinally by the virtual bender test reproduces its dispersion relation
// omega = 2 sqrt(k/m) sin(kappa a / 2): the phase of each sphere's motion at the drive frequency,
// taken over the whole passage of a burst (before the echo from the far end returns), falls by
// kappa a per sphere along the chain.
#include <catch2/catch.hpp>

#include "lattice_scenes.hpp"

#include "benderlab/waves/chain_dispersion.hpp"

#include <cmath>
#include <complex>
#include <numbers>

using namespace benderlab;
using namespace benderlab::waves;

namespace {

// Phase of the Fourier component at angular frequency w of a sampled signal.
double phase_at(const std::vector<double>& u, double dt, double w) {
  std::complex<double> sum = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) sum += u[k] * std::exp(std::complex<double>(0.0, -w * dt * k));
  return std::arg(sum);
}

// Measured kappa a at a drive of `fraction` of the cut-off: the mean phase drop per sphere from
// sphere 5 to sphere 40 of a 400-sphere chain.
double measured_kappa_a(double fraction, const Chain& chain, const Lattice& lattice) {
  const double omega = fraction * 2.0 * std::sqrt(chain.stiffness_n_m / chain.mass_kg);
  BenderTestSettings test;
  test.axis = DriveAxis::z;
  test.pulse.frequency_hz = omega / (2.0 * std::numbers::pi);
  test.pulse.cycles = 10;
  test.pulse.window = PulseWindow::hann;
  test.pulse.amplitude_m = 1e-13;
  test.transmitter = lattice.rows.front();
  std::vector<int> sites;
  for (int s = 5; s <= 40; ++s) sites.push_back(s);
  test.receivers = test::row_receivers(lattice, sites);
  // The burst and its slowest part pass sphere 40 well before the echo from sphere 400 is back.
  const double w0 = std::sqrt(chain.stiffness_n_m / chain.mass_kg);
  test.duration_s = 250.0 / w0;
  const VirtualShot shot = run_bender_test(lattice.state, {}, test);
  double previous = 0.0, unwrapped = 0.0, first = 0.0;
  for (std::size_t r = 0; r < sites.size(); ++r) {
    const double p = phase_at(shot.trace.channel(test.receivers[r].name).values, shot.trace.dt(), omega);
    if (r == 0) {
      unwrapped = first = p;
    } else {
      double step = p - previous;
      step -= 2.0 * std::numbers::pi * std::round(step / (2.0 * std::numbers::pi));
      unwrapped += step;
    }
    previous = p;
  }
  return -(unwrapped - first) / static_cast<double>(sites.size() - 1);
}

} // namespace

TEST_CASE("a driven chain follows omega = 2 sqrt(k/m) sin(kappa a / 2) up to near the cut-off", "[chain]") {
  LatticeSettings settings = test::clay_lattice(LatticeKind::chain, 400);
  const Lattice lattice = build_lattice(settings);
  const Chain chain{settings.contact.normal_stiffness_n_m, lattice.state.particles.mass.front(), lattice.spacing_m};
  for (double fraction : {0.2, 0.5, 0.8}) {
    const double expected = 2.0 * std::asin(fraction);
    const double measured = measured_kappa_a(fraction, chain, lattice);
    INFO("omega / omega_c = " << fraction << ": kappa a measured " << measured << ", dispersion relation "
                              << expected << ", long-wave (non-dispersive) " << 2.0 * fraction);
    CHECK(measured == Approx(expected).epsilon(0.005));
    // The dispersion is resolved: the non-dispersive line is further off than the tolerance.
    if (fraction >= 0.5) CHECK(std::abs(measured - 2.0 * fraction) > 0.02 * expected);
  }
}
