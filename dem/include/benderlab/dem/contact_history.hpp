#pragma once
// Contact history as plain records, for snapshots: the loaded springs of sphere pairs and of
// sphere-wall contacts (pairs out of contact have none).
#include "benderlab/dem/geometry.hpp"

#include <cstdint>

namespace benderlab::dem {

template <int D> struct PairHistory {
  std::uint32_t first = 0; // first < second
  std::uint32_t second = 0;
  Vec<D> tangential_spring_m = Vec<D>::Zero();
  Vec<D> rolling_spring_m = Vec<D>::Zero();
};

template <int D> struct WallHistory {
  std::uint32_t wall = 0;
  std::uint32_t sphere = 0;
  Vec<D> tangential_spring_m = Vec<D>::Zero();
  Vec<D> rolling_spring_m = Vec<D>::Zero();
};

} // namespace benderlab::dem
