#pragma once
// What a run measures about its packing (thesis 3.4-3.5). SI units; in pseudo-2-D runs stresses
// are forces per unit area of a slab of out-of-plane thickness `thickness_m` (state it: the
// thesis' specimens are one sphere diameter thick).
#include "benderlab/dem/system.hpp"

namespace benderlab::dem {

// Normal stress the spheres exert on a wall (Pa, compressive positive): the force along the wall's
// normal divided by the loaded area, `length_m` along the wall times `thickness_m` (pseudo-2-D), or
// the wall's area `length_m` x `thickness_m` in 3-D.
template <int D>
double wall_normal_stress(const System<D>& system, std::size_t wall, double length_m, double thickness_m);

} // namespace benderlab::dem
