// The mean-field (Voigt) shear modulus of the contact network against closed forms derived by
// hand for lattices where the affine assumption is exact (docs/lattice-waves.md):
//   square, free rotation: G = kt / 2;  hexagonal: G = sqrt(3) (kn + kt) / 4   (N/m, per unit
// thickness), and against the long-wave speed of the plane-wave model: G = rho c^2.
#include <catch2/catch.hpp>

#include "lattice_scenes.hpp"

#include "benderlab/waves/lattice_theory.hpp"
#include "benderlab/waves/mean_field_stiffness.hpp"

#include <cmath>

using namespace benderlab;
using namespace benderlab::waves;

namespace {

// The lattice made periodic along z too (no wall), so that every sphere has all its contacts.
dem::System<2> periodic(const Lattice& lattice, int rows) {
  dem::SceneState<2> state = lattice.state;
  state.walls.clear();
  state.box.upper_m.y() = rows * lattice.row_spacing_m;
  state.box.periodic = {true, true};
  return dem::System<2>(state, {});
}

} // namespace

TEST_CASE("mean-field shear modulus of periodic lattices matches the closed forms", "[mean_field]") {
  const double thickness = 1e-6;
  for (LatticeKind kind : {LatticeKind::square, LatticeKind::hexagonal}) {
    const LatticeSettings settings = test::clay_lattice(kind, 10);
    const Lattice lattice = build_lattice(settings);
    const dem::System<2> system = periodic(lattice, settings.rows);
    const double area = system.box().length_m().prod();
    const MeanFieldStiffness g = mean_field_shear_stiffness(system, area, thickness);
    const double kn = settings.contact.normal_stiffness_n_m, kt = settings.contact.tangential_stiffness_n_m;
    const double closed_form = kind == LatticeKind::square ? kt / 2.0 : std::sqrt(3.0) / 4.0 * (kn + kt);
    CHECK(g.shear_modulus_pa * thickness == Approx(closed_form).epsilon(1e-9));
    CHECK(g.mechanical_contacts == static_cast<std::size_t>((kind == LatticeKind::square ? 2 : 3) * 4 * 10));
    // The plane-wave model's long-wave modulus carries the prestress softening (~4 overlap / a).
    const double wave_modulus = long_wave_shear_modulus_n_m(shear_wave_model(settings), settings);
    CHECK(wave_modulus == Approx(closed_form).epsilon(1e-2));
    CHECK(wave_modulus < closed_form);
  }
}

TEST_CASE("mean-field stiffness refuses a zero area or thickness", "[mean_field]") {
  const Lattice lattice = build_lattice(test::clay_lattice(LatticeKind::square, 4));
  const dem::System<2> system(lattice.state, {});
  CHECK_THROWS_WITH(mean_field_shear_stiffness(system, 0.0, 1e-6), Catch::Contains("area"));
  CHECK_THROWS_WITH(mean_field_shear_stiffness(system, 1e-10, -1.0), Catch::Contains("thickness"));
}
