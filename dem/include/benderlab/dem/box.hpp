#pragma once
// The simulation box: an axis-aligned region, each axis periodic or bounded (by walls or by nothing).
#include "benderlab/dem/geometry.hpp"

#include <array>

namespace benderlab::dem {

template <int D> struct Box {
  Vec<D> lower_m = Vec<D>::Zero();
  Vec<D> upper_m = Vec<D>::Zero();
  std::array<bool, D> periodic{};

  Vec<D> length_m() const { return upper_m - lower_m; }
  bool any_periodic() const {
    for (bool p : periodic) {
      if (p) return true;
    }
    return false;
  }
};

} // namespace benderlab::dem
