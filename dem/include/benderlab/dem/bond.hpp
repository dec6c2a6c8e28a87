#pragma once
// Permanent bonds between neighbouring spheres of a rod. They are kept apart from the neighbour
// search: bonded pairs belong to one rod, and spheres of one rod never meet through contacts.
#include <cstdint>

namespace benderlab::dem {

struct Bond {
  std::uint32_t first = 0;
  std::uint32_t second = 0;
};

// Bonds first_bond .. first_bond + count - 1, taken in that order. With count > 1 they form a
// chain: bond first_bond + k joins spheres first_sphere + k and first_sphere + k + 1.
struct BondRun {
  std::uint32_t first_bond;
  std::uint32_t count;
  std::uint32_t first_sphere;
};

} // namespace benderlab::dem
