#include <catch2/catch.hpp>

#include "benderlab/waves/chain_dispersion.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace benderlab::waves;

// Independent reference: the normal modes of a finite chain with both ends fixed are the
// eigenvalues of its stiffness matrix; mode j has wavenumber j pi / ((N+1) a).
TEST_CASE("chain dispersion matches the normal modes of a fixed-fixed chain", "[chain]") {
  const Chain chain{250.0, 2.0e-3, 0.01};
  const int n = 40;
  Eigen::MatrixXd stiffness = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    stiffness(i, i) = 2.0 * chain.stiffness_n_m;
    if (i + 1 < n) stiffness(i, i + 1) = stiffness(i + 1, i) = -chain.stiffness_n_m;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> modes(stiffness / chain.mass_kg);
  for (int j = 1; j <= n; ++j) {
    const double kappa = j * std::numbers::pi / ((n + 1) * chain.spacing_m);
    const double omega_numeric = std::sqrt(modes.eigenvalues()(j - 1));
    CHECK(angular_frequency(chain, kappa) == Approx(omega_numeric).epsilon(1e-10));
  }
  // The highest mode approaches, and never passes, the cut-off.
  CHECK(std::sqrt(modes.eigenvalues().maxCoeff()) < 2.0 * std::numbers::pi * cutoff_frequency_hz(chain));
}

TEST_CASE("long waves travel at a sqrt(k/m) and group speed vanishes at the zone edge", "[chain]") {
  const Chain chain{1e3, 1.364e-15, 1e-6};
  const double tiny_kappa = 1e-4 / chain.spacing_m;
  CHECK(phase_speed(chain, tiny_kappa) == Approx(long_wave_speed(chain)).epsilon(1e-8));
  CHECK(group_speed(chain, std::numbers::pi / chain.spacing_m) ==
        Approx(0.0).margin(1e-9 * long_wave_speed(chain)));
}
