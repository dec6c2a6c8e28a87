#pragma once
// The "loaded" particles of the thesis' Chapter 4 (Figure 4.11e-f): rods (a sphere without a rod
// counts as its own) with a mechanical contact with another rod, which carry the force chains.
#include "benderlab/dem/system.hpp"

#include <vector>

namespace benderlab::cli {

// Per sphere: true when its rod carries mechanical force.
std::vector<bool> force_carrying_spheres(const dem::System<2>& specimen);

// The fraction of rods (and lone spheres) that carry mechanical force.
double force_carrying_fraction(const dem::System<2>& specimen);

} // namespace benderlab::cli
