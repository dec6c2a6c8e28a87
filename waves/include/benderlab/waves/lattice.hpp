#pragma once
// Regular packings of equal spheres for checking the virtual bender test against theory
// (docs/lattice-waves.md), pseudo-2-D in the x-z plane, SI units:
//   - square: rows of spheres on a square grid of spacing a = 2R - overlap;
//   - hexagonal: rows at spacing a, every other row shifted by a/2, rows h = a sqrt(3)/2 apart;
//   - chain: one column of spheres along z (the 1-D chain of chain_dispersion.hpp).
// Row 0 (lowest, at z = R) is the transmitter layer; the box is periodic along x (except for the
// chain) and closed at the top by a wall that presses on the last row, so every contact is
// compressed by the same overlap (force kn x overlap) and the packing starts in equilibrium: each
// spring stays loaded while a small wave passes, as the linear theory assumes.

#include "benderlab/dem/interaction_parameters.hpp"
#include "benderlab/dem/system.hpp"

#include <cstdint>
#include <vector>

namespace benderlab::waves {

enum class LatticeKind { square, hexagonal, chain };

struct LatticeSettings {
  LatticeKind kind = LatticeKind::square;
  int columns = 8;                // spheres per row, periodic along x (ignored for the chain)
  int rows = 100;                 // along z, row 0 is the transmitter
  double radius_m = 0.5e-6;       // thesis Table 3.1
  double density_kg_m3 = 2605.0;  // thesis Table 3.1
  double overlap_m = 0.5e-9;      // every contact, 1e-3 R by default
  dem::ContactParameters contact; // spheres and the top wall; rolling and damping are allowed
};

struct Lattice {
  dem::SceneState<2> state;
  std::vector<std::vector<std::uint32_t>> rows; // sphere indices of each row, row 0 lowest
  double spacing_m = 0.0;                       // a: distance between touching centres
  double row_spacing_m = 0.0;                   // h: a (square, chain) or a sqrt(3)/2 (hexagonal)
};

// The checks' lattice: 4 columns of the thesis' spheres (Table 3.1: R = 0.5 um, 2605 kg/m3,
// kn = 1e3 N/m, kt = 2/7 kn), friction 0.5 (never reached by a small wave), no damping, no
// rolling spring: the contact law the analytic waves of lattice_theory.hpp assume.
LatticeSettings clay_sphere_lattice(LatticeKind kind, int rows);

// Throws std::invalid_argument naming the setting that is out of range (fewer than 3 rows, fewer
// than 3 columns, overlap outside (0, R/10], or contact parameters the engine refuses).
Lattice build_lattice(const LatticeSettings& settings);

} // namespace benderlab::waves
