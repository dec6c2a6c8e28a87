// The virtual test as one measurement (waves/virtual_test.hpp) on the lattices, whose speed is
// known: the headline is the long-wave limit of the dispersion, within 0.05 % of theory and
// with an interval around it; without receiver slabs it falls back to the time domain, flagged.
#include <catch2/catch.hpp>

#include "lattice_scenes.hpp"

#include "benderlab/waves/lattice_theory.hpp"
#include "benderlab/waves/virtual_test.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

using namespace benderlab;
using namespace benderlab::waves;

namespace {

bool has(const std::vector<std::string>& flags, const char* flag) {
  return std::find(flags.begin(), flags.end(), flag) != flags.end();
}

} // namespace

TEST_CASE("virtual test: a lattice's headline is its long-wave speed, with an interval and no flag", "[virtual_test]") {
  for (LatticeKind kind : {LatticeKind::square, LatticeKind::hexagonal}) {
    const LatticeBenderPlan lattice = plan_lattice_bender_test(test::clay_lattice(kind, 160));
    const VirtualTestPlan plan = lattice_test_plan(lattice, {});
    VirtualTestOptions options;
    options.linearity_check = false;
    const VirtualTestResult r = run_virtual_test(plan, options);
    const Headline& h = r.headline;
    INFO("headline " << h.vs_m_s << " m/s (" << h.vs_ci95_low_m_s << "-" << h.vs_ci95_high_m_s << "), theory "
                     << lattice.theory_vs_m_s << ", " << h.method);
    REQUIRE(h.found);
    CHECK(h.vs_m_s == Approx(lattice.theory_vs_m_s).epsilon(5e-4));
    CHECK(h.vs_ci95_low_m_s < h.vs_m_s);
    CHECK(h.vs_ci95_high_m_s > h.vs_m_s);
    CHECK(h.flags.empty());
    CHECK(h.method.rfind("Vs0", 0) == 0);
    CHECK(h.g0_pa == Approx(plan.density.dry_kg_m3 * h.vs_m_s * h.vs_m_s).epsilon(1e-12));
    // The time-domain methods are there beside it, and the static probe agrees with rho Vs0^2.
    CHECK(r.time_domain.fits.size() == 7);
    REQUIRE(plan.static_probe);
    CHECK(plan.static_probe->shear_modulus_pa == Approx(h.g0_pa).epsilon(0.005));
  }
}

TEST_CASE("virtual test: a Vs0 far from the static probe's speed is flagged", "[virtual_test]") {
  // The square lattice's static probe equals rho Vs0^2 within 0.13 %; against a probe that read a
  // modulus 2x as high Vs0 is 29 % below its speed (the flag), against 1.3x 12 % (no flag).
  const LatticeBenderPlan lattice = plan_lattice_bender_test(test::clay_lattice(LatticeKind::square, 160));
  VirtualTestOptions options;
  options.linearity_check = false;
  for (const double factor : {2.0, 1.3}) {
    VirtualTestPlan plan = lattice_test_plan(lattice, {});
    REQUIRE(plan.static_probe);
    plan.static_probe->shear_modulus_pa *= factor;
    INFO("static modulus x " << factor);
    CHECK(has(run_virtual_test(plan, options).headline.flags, flag_static_disagrees) == (factor == 2.0));
  }
}

TEST_CASE("virtual test: without slabs the headline is the arrival fits' median, flagged", "[virtual_test]") {
  const LatticeBenderPlan lattice = plan_lattice_bender_test(test::clay_lattice(LatticeKind::square, 160));
  VirtualTestPlan plan = lattice_test_plan(lattice, {});
  plan.slab_spacing_m = 0.0; // receivers not declared as slabs: no dispersion analysis
  VirtualTestOptions options;
  options.linearity_check = true;
  const VirtualTestResult r = run_virtual_test(plan, options);
  CHECK_FALSE(r.dispersion);
  CHECK(has(r.headline.flags, flag_no_dispersion));
  CHECK(r.headline.vs_m_s == Approx(median_arrival_fit_vs_m_s(r.time_domain)));
  CHECK(r.headline.vs_ci95_low_m_s <= r.headline.vs_m_s);
  // The lattice responds linearly: the half-amplitude run, doubled, is the full one.
  CHECK(r.linearity_error < 1e-6);
  CHECK_FALSE(has(r.headline.flags, flag_nonlinear));
  CHECK(r.runs == 2);
}

TEST_CASE("virtual test: the replicates' headline is their mean with the interval of their spread", "[virtual_test]") {
  std::vector<Headline> replicates(3);
  const double vs[3] = {29.0, 32.0, 24.0};
  for (int k = 0; k < 3; ++k) {
    replicates[k].found = true;
    replicates[k].vs_m_s = vs[k];
    replicates[k].g0_pa = 1000.0 * vs[k] * vs[k];
    replicates[k].g0_saturated_pa = 1600.0 * vs[k] * vs[k];
    replicates[k].method = "Vs0";
  }
  replicates[2].flags = {flag_scattering};
  const Headline h = replicate_headline(replicates);
  // Mean 28.333, sample SD 4.0415, t(0.975, 2) = 4.3027: half-width 10.04 m/s.
  CHECK(h.vs_m_s == Approx(85.0 / 3.0));
  CHECK(h.vs_ci95_high_m_s - h.vs_m_s == Approx(4.302652729911275 * std::sqrt(49.0 / 3.0) / std::sqrt(3.0)));
  CHECK(h.vs_m_s - h.vs_ci95_low_m_s == Approx(h.vs_ci95_high_m_s - h.vs_m_s));
  CHECK(h.g0_pa == Approx(1000.0 * (29.0 * 29.0 + 32.0 * 32.0 + 24.0 * 24.0) / 3.0));
  CHECK(h.flags == std::vector<std::string>{flag_scattering});
  CHECK_THROWS_AS(replicate_headline({replicates[0]}), std::invalid_argument);
  replicates[1].found = false;
  CHECK_THROWS_AS(replicate_headline(replicates), std::invalid_argument);
}
