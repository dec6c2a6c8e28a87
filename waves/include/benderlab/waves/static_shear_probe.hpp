#pragma once
// The static comparison of the virtual bender test (issue #6 (b)): a small homogeneous shear
// strain increment, relaxed, and the shear stress increment it takes. Pseudo-2-D, SI units.
//   1. every sphere is held and moved with v_x = rate (z - z_bottom) for `ramp_steps` steps, so
//      that it ends displaced by gamma (z - z_bottom) (z_bottom the mean height of the `bottom`
//      layer) and the contact springs, tangential ones included, carry the affine strain;
//   2. the `bottom` and `top` layers stay held (inverse mass 0, at rest) and the spheres between
//      them are released and relax under a background drag (and contact dashpots of
//      0.2 sqrt(k m) where the law has none, to damp rotations) until their kinetic energy is
//      below `kinetic_to_elastic` of the spring energy the shear added, or `max_steps`;
//   3. the shear stress is minus the x-force the other spheres exert on the top layer over the
//      loaded area, width x thickness; the same run with no strain, for as many steps, gives the
//      stress before it, so G = (tau(gamma) - tau(0)) / gamma is the relaxed (non-affine) modulus.
// Walls named "bottom" and "top" are taken away (the held layers replace them: a wall would hold
// the top layer by its own tangential spring); the others stay: with the side walls of a four-wall clay specimen the rods that
// move towards a side wall also push on it, so there it is a shear of a confined box, not of an
// unbounded layer (docs/virtual-bender-test.md).

#include "benderlab/dem/system.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace benderlab::waves {

struct StaticProbeSettings {
  double shear_strain = 1e-6;
  double background_damping_kg_s = 0.0; // 0: sqrt(kn m) / 20 of the lightest sphere
  double kinetic_to_elastic = 1e-6;
  std::uint64_t ramp_steps = 1000;
  std::uint64_t check_interval_steps = 500;
  std::uint64_t max_steps = 2'000'000;
};

struct StaticProbeResult {
  double shear_modulus_pa = 0.0;
  double stress_before_pa = 0.0; // tau with no strain (the held layers' own load), Pa
  double stress_after_pa = 0.0;
  std::uint64_t steps = 0;       // relaxation steps of each run (after the ramp)
  bool converged = false;        // the sheared run reached the kinetic-energy criterion
};

// Called now and then with the part of the probe done, in [0, 1] (the sheared run counts as the
// first half: an estimate, as it may stop before its step cap).
using ProbeProgress = std::function<void(double fraction_done)>;

// Throws std::invalid_argument for an empty or overlapping layer, a top layer not above the
// bottom one, a non-positive width or thickness, or a strain that is not finite and > 0.
StaticProbeResult static_shear_probe(const dem::SceneState<2>& state, const dem::SystemSettings& system,
                                     const std::vector<std::uint32_t>& bottom, const std::vector<std::uint32_t>& top,
                                     double width_m, double thickness_m, const StaticProbeSettings& settings = {},
                                     const ProbeProgress& progress = {});

} // namespace benderlab::waves
