#pragma once
// The mean-field (Voigt, affine) shear stiffness C_xzxz of a pseudo-2-D packing from its contact
// network (Luding 2005; thesis 1.1.5 and eq. 2.18): every particle moves with a uniform strain and
// rotates with the continuum, so a contact between particles with centres X_i, X_j sees the
// relative displacement eps (X_j - X_i). For a simple shear gamma (eps_xz = gamma / 2) and contact
// normal n, tangent t = (-n_z, n_x), branch b = X_j - X_i:
//   G = 1/(A T) sum_c [ k_n (n_x b_z + n_z b_x)^2 + k_t (t_x b_z + t_z b_x)^2 ] / 4
// with A the specimen's area in the x-z plane and T the out-of-plane thickness (Pa).
// A particle is a rod (its centre of mass; the bonds inside it are taken as rigid) or a sphere
// without a rod. Mechanical contacts count with kn and kt; a long-range electro-chemical pair
// inside its range counts as a normal spring of +kCoul (like charges: the repulsion grows as
// the gap closes) or -kCoul (unlike: the attraction grows), as issue #6 prescribes. Walls are
// boundaries, not counted. It is an upper bound on the true (relaxed) modulus; exact for the
// hexagonal and square lattices of lattice.hpp (docs/lattice-waves.md).

#include "benderlab/dem/system.hpp"

#include <cstddef>

namespace benderlab::waves {

struct MeanFieldStiffness {
  double shear_modulus_pa = 0.0;
  std::size_t mechanical_contacts = 0;
  std::size_t long_range_springs = 0; // of which repulsive (+kCoul) or attractive (-kCoul) below
  std::size_t attractive_springs = 0;
};

// Throws std::invalid_argument when the area or thickness is not finite and positive.
MeanFieldStiffness mean_field_shear_stiffness(const dem::System<2>& system, double area_m2, double thickness_m);

} // namespace benderlab::waves
