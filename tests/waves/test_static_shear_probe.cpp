// The static shear probe against the lattices' relaxed shear modulus (docs/lattice-waves.md):
// square G = kt/2 with free rotation, hexagonal sqrt(3)(kn + kt)/4, per unit thickness; the
// prestress softening -f0/a of the plane-wave model applies to statics too.
#include <catch2/catch.hpp>

#include "lattice_scenes.hpp"

#include "benderlab/waves/lattice_theory.hpp"
#include "benderlab/waves/static_shear_probe.hpp"

#include <algorithm>
#include <cmath>

using namespace benderlab;
using namespace benderlab::waves;

// The held layers cannot rotate, which stiffens the rows next to them: the error falls with
// the height (measured +2.0 / +1.2 / +0.7 % square, +1.0 / +0.4 / +0.2 % hexagonal at 24 / 48 /
// 96 rows).
TEST_CASE("static shear probe on lattices tends to their relaxed shear modulus", "[static_probe]") {
  const double thickness = 1e-6;
  for (LatticeKind kind : {LatticeKind::square, LatticeKind::hexagonal}) {
    double previous_error = 1.0;
    for (int rows : {24, 96}) {
      const LatticeSettings settings = test::clay_lattice(kind, rows);
      const Lattice lattice = build_lattice(settings);
      const double width = lattice.state.box.length_m().x();
      std::vector<double> done;
      const StaticProbeResult r = static_shear_probe(lattice.state, {}, lattice.rows.front(), lattice.rows.back(),
                                                     width, thickness, {}, [&](double f) { done.push_back(f); });
      // Progress: never backwards, within [0, 1], the reference run (second half) complete.
      REQUIRE_FALSE(done.empty());
      CHECK(std::is_sorted(done.begin(), done.end()));
      CHECK(done.front() >= 0.0);
      CHECK(done.back() == Approx(1.0));
      const double expected = long_wave_shear_modulus_n_m(shear_wave_model(settings), settings) / thickness;
      const double error = r.shear_modulus_pa / expected - 1.0;
      INFO("kind " << static_cast<int>(kind) << ", " << rows << " rows: G = " << r.shear_modulus_pa << " Pa, "
                   << 100.0 * error << " % after " << r.steps << " steps");
      CHECK(r.converged);
      CHECK(std::abs(error) < (rows == 96 ? 0.01 : 0.025));
      CHECK(std::abs(error) < previous_error);
      previous_error = std::abs(error);
      // No strain, no stress: the lattice starts in equilibrium.
      CHECK(std::abs(r.stress_before_pa) < 1e-6 * std::abs(r.stress_after_pa));
    }
  }
}

TEST_CASE("static shear probe refuses overlapping or misplaced layers", "[static_probe]") {
  const Lattice lattice = build_lattice(test::clay_lattice(LatticeKind::square, 8));
  CHECK_THROWS_WITH(static_shear_probe(lattice.state, {}, lattice.rows[0], lattice.rows[0], 1e-5, 1e-6),
                    Catch::Contains("in both layers"));
  CHECK_THROWS_WITH(static_shear_probe(lattice.state, {}, lattice.rows[5], lattice.rows[1], 1e-5, 1e-6),
                    Catch::Contains("not above"));
}
