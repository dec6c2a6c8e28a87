#include <catch2/catch.hpp>

#include "benderlab/models/interaction_stiffness.hpp"

#include <cmath>
#include <stdexcept>

using namespace benderlab::models;

namespace {
const HertzEdgeFaceContact hertz{}; // thesis §4.4.1: E* 1 GPa, r 0.05 um, A 1 um^2
const BoltDoubleLayer bolt{};       // T 293.15 K, c0 20 mol/m3, beta 1e16 m/mol, x0 2e-10 m

template <class F> double central_difference(F f, double x, double h) {
  return (f(x + h) - f(x - h)) / (2.0 * h);
}
} // namespace

// By hand: 4/3 x 1e9 x sqrt(5e-8) / 1e-12 x (1e-9)^1.5 = 4/3 x 2.2360680e17 x 3.1622777e-14.
TEST_CASE("Hertz interaction stress of eq. 4.3 at 1 nm", "[interaction]") {
  CHECK(hertz_interaction_stress_pa(hertz, 1e-9) == Approx(9428.090).epsilon(1e-6));
  CHECK(hertz_indentation_m(hertz, 9428.090415820634) == Approx(1e-9).epsilon(1e-12));
}

// By hand: 64 R T c0 = 64 x 8.314472 x 293.15 x 20 = 3.119856e6 Pa and
// 10^(-0.4343 (d + x0) 2 sqrt(2e17)): at d = 0, 10^-0.0776896 = 0.836199.
TEST_CASE("Bolt repulsion of eq. 4.5 and its inverse eq. 4.4", "[interaction]") {
  CHECK(bolt_repulsive_stress_pa(bolt, 0.0) == Approx(3.119856e6 * 0.836199).epsilon(1e-5));
  for (double d : {0.0, 1e-9, 5e-9, 20e-9})
    CHECK(bolt_distance_m(bolt, bolt_repulsive_stress_pa(bolt, d)) ==
          Approx(d).margin(1e-20).epsilon(1e-10));
}

TEST_CASE("interaction stiffnesses are the analytic derivatives of eq. 4.3 and 4.5",
          "[interaction]") {
  for (double x : {0.3e-9, 1e-9, 4e-9}) {
    const double h = 1e-4 * x;
    CHECK(hertz_interaction_stiffness_pa_per_m(hertz, x) ==
          Approx(central_difference([](double d) { return hertz_interaction_stress_pa(hertz, d); },
                                    x, h))
              .epsilon(1e-7));
    // Repulsion falls with distance: the stiffness is the magnitude of a negative slope.
    CHECK(bolt_repulsive_stiffness_pa_per_m(bolt, x) ==
          Approx(
              -central_difference([](double d) { return bolt_repulsive_stress_pa(bolt, d); }, x, h))
              .epsilon(1e-7));
  }
}

// Thesis §4.4.1 (Figure 4.7): the electro-chemical interaction is stiffer than the mechanical
// one "at any level of stress". With the printed parameters the Hertz stiffness grows as
// sigma^(1/3) and the double-layer one as sigma, so the claim holds from their crossover,
// about 20.5 kPa, up to the largest double-layer stress (2.61 MPa, at zero distance); below the
// crossover the Hertz contact is the stiffer (docs/g0-models.md).
TEST_CASE("electro-chemical interaction is stiffer from the crossover to contact",
          "[interaction]") {
  const double crossover = stiffness_crossover_stress_pa(hertz, bolt);
  CHECK(crossover == Approx(20.4755e3).epsilon(1e-4));
  CHECK(bolt_stiffness_at_stress_pa_per_m(bolt, crossover) ==
        Approx(hertz_stiffness_at_stress_pa_per_m(hertz, crossover)).epsilon(1e-10));
  const double top = bolt_repulsive_stress_pa(bolt, 0.0);
  for (double sigma = 1.01 * crossover; sigma <= top; sigma *= 1.1)
    CHECK(bolt_stiffness_at_stress_pa_per_m(bolt, sigma) >
          hertz_stiffness_at_stress_pa_per_m(hertz, sigma));
  for (double sigma = 1.0; sigma < 0.99 * crossover; sigma *= 1.5)
    CHECK(bolt_stiffness_at_stress_pa_per_m(bolt, sigma) <
          hertz_stiffness_at_stress_pa_per_m(hertz, sigma));
}

TEST_CASE("interaction laws reject negative displacement and unreachable stress", "[interaction]") {
  CHECK_THROWS_AS(hertz_interaction_stress_pa(hertz, -1e-9), std::invalid_argument);
  CHECK_THROWS_WITH(hertz_interaction_stress_pa(hertz, -1e-9),
                    Catch::Contains("eq. 4.3") && Catch::Contains("-1e-09"));
  CHECK_THROWS_WITH(bolt_repulsive_stress_pa(bolt, -1e-9), Catch::Contains("eq. 4.5"));
  CHECK_THROWS_WITH(bolt_distance_m(bolt, 5e6),
                    Catch::Contains("eq. 4.4") && Catch::Contains("5e+06"));
  CHECK_THROWS_WITH(bolt_repulsive_stress_pa({293.15, 0.0, 1e16, 2e-10}, 1e-9),
                    Catch::Contains("c0"));
}
