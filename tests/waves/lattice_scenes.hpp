#pragma once
// Lattices and bender-test settings shared by the waves tests (waves::clay_sphere_lattice: the
// thesis' spheres, no damping, no rolling spring).
#include "benderlab/waves/bender_test.hpp"
#include "benderlab/waves/lattice.hpp"

#include <string>
#include <vector>

namespace benderlab::waves::test {

inline LatticeSettings clay_lattice(LatticeKind kind, int rows) { return clay_sphere_lattice(kind, rows); }

// One receiver per listed row, named "row_<n>".
inline std::vector<Receiver> row_receivers(const Lattice& lattice, const std::vector<int>& rows) {
  std::vector<Receiver> receivers;
  for (int r : rows) receivers.push_back({"row_" + std::to_string(r), lattice.rows.at(static_cast<std::size_t>(r))});
  return receivers;
}

} // namespace benderlab::waves::test
