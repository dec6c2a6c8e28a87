#pragma once
// Lattices and bender-test settings shared by the waves tests: clay-sized spheres (thesis Table
// 3.1: R = 0.5 um, 2605 kg/m3, kn = 1e3 N/m, kt = 2/7 kn), no damping, no rolling spring.
#include "benderlab/waves/bender_test.hpp"
#include "benderlab/waves/lattice.hpp"

#include <string>
#include <vector>

namespace benderlab::waves::test {

inline LatticeSettings clay_lattice(LatticeKind kind, int rows) {
  LatticeSettings s;
  s.kind = kind;
  s.rows = rows;
  s.columns = 4;
  s.contact.normal_stiffness_n_m = 1e3;
  s.contact.tangential_stiffness_n_m = 2.0 / 7.0 * 1e3;
  s.contact.friction_coefficient = 0.5;
  return s;
}

// One receiver per listed row, named "row_<n>".
inline std::vector<Receiver> row_receivers(const Lattice& lattice, const std::vector<int>& rows) {
  std::vector<Receiver> receivers;
  for (int r : rows) receivers.push_back({"row_" + std::to_string(r), lattice.rows.at(static_cast<std::size_t>(r))});
  return receivers;
}

} // namespace benderlab::waves::test
