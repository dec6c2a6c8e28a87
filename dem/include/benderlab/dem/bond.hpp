#pragma once
// Permanent bonds between neighbouring spheres of a rod. They are kept apart from the neighbour
// search: bonded pairs belong to one rod, and spheres of one rod never meet through contacts.
#include <cstdint>

namespace benderlab::dem {

struct Bond {
  std::uint32_t first = 0;
  std::uint32_t second = 0;
};

} // namespace benderlab::dem
