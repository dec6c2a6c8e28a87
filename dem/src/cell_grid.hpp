#pragma once
// Uniform cell grid for the neighbour search: cells at least one cut-off wide, so every partner of
// a sphere lies in its own or an adjacent cell. Periodic axes wrap; bounded axes span the spheres.
#include "benderlab/dem/box.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace benderlab::dem {

template <int D> class CellGrid {
public:
  CellGrid(const Box<D>& box, const std::vector<Vec<D>>& positions, double cutoff_m) {
    const std::size_t n = positions.size();
    Vec<D> low = box.lower_m;
    Vec<D> extent = box.length_m();
    for (int a = 0; a < D; ++a) {
      periodic_[static_cast<std::size_t>(a)] = box.periodic[static_cast<std::size_t>(a)];
      if (!periodic_[static_cast<std::size_t>(a)]) {
        double lo = 0.0;
        double hi = 0.0;
        if (n > 0) {
          lo = hi = positions[0][a];
          for (const auto& x : positions) {
            lo = std::min(lo, x[a]);
            hi = std::max(hi, x[a]);
          }
        }
        low[a] = lo;
        extent[a] = hi - lo;
      }
      count_[static_cast<std::size_t>(a)] =
          std::max<long>(1, static_cast<long>(std::floor(extent[a] / cutoff_m)));
    }
    // A sparse cloud must not allocate more cells than a few per sphere.
    const auto cell_limit = static_cast<long>(4 * n + 64);
    while (total_cells() > cell_limit) {
      auto widest = std::max_element(count_.begin(), count_.end());
      *widest = std::max<long>(1, *widest / 2);
    }
    for (int a = 0; a < D; ++a) {
      origin_[static_cast<std::size_t>(a)] = low[a];
      const auto count = static_cast<double>(count_[static_cast<std::size_t>(a)]);
      inverse_size_[static_cast<std::size_t>(a)] = extent[a] > 0.0 ? count / extent[a] : 0.0;
    }
    bin(positions);
  }

  // Calls visit(j) for every sphere j in the cells around x, each sphere once: on a periodic axis
  // with fewer than three cells the wrapped neighbours coincide and are taken once.
  template <class Visit> void for_each_neighbour_cell(const Vec<D>& x, Visit&& visit) const {
    const std::array<long, D> home = cell_of(x);
    std::array<std::array<long, 3>, D> along{};
    std::array<std::size_t, D> choices{};
    for (std::size_t a = 0; a < D; ++a) {
      for (long step = -1; step <= 1; ++step) {
        long c = home[a] + step;
        if (periodic_[a]) {
          c = (c + count_[a]) % count_[a];
        } else if (c < 0 || c >= count_[a]) {
          continue;
        }
        bool seen = false;
        for (std::size_t k = 0; k < choices[a]; ++k) seen = seen || along[a][k] == c;
        if (!seen) along[a][choices[a]++] = c;
      }
    }
    std::size_t combinations = 1;
    for (std::size_t a = 0; a < D; ++a) combinations *= choices[a];
    for (std::size_t combo = 0; combo < combinations; ++combo) {
      std::size_t rest = combo;
      long index = 0;
      long stride = 1;
      for (std::size_t a = 0; a < D; ++a) {
        index += along[a][rest % choices[a]] * stride;
        rest /= choices[a];
        stride *= count_[a];
      }
      const auto cell = static_cast<std::size_t>(index);
      for (std::uint32_t k = start_[cell]; k < start_[cell + 1]; ++k) visit(members_[k]);
    }
  }

private:
  long total_cells() const {
    long total = 1;
    for (long c : count_) total *= c;
    return total;
  }

  std::array<long, D> cell_of(const Vec<D>& x) const {
    std::array<long, D> cell{};
    for (std::size_t a = 0; a < D; ++a) {
      const auto c = static_cast<long>(std::floor((x[static_cast<int>(a)] - origin_[a]) * inverse_size_[a]));
      cell[a] = std::clamp<long>(c, 0, count_[a] - 1);
    }
    return cell;
  }

  std::size_t flat_index(const Vec<D>& x) const {
    const std::array<long, D> cell = cell_of(x);
    long index = 0;
    long stride = 1;
    for (std::size_t a = 0; a < D; ++a) {
      index += cell[a] * stride;
      stride *= count_[a];
    }
    return static_cast<std::size_t>(index);
  }

  // Counting sort: members of a cell stay in increasing sphere order, so the search is deterministic.
  void bin(const std::vector<Vec<D>>& positions) {
    const auto cells = static_cast<std::size_t>(total_cells());
    start_.assign(cells + 1, 0);
    std::vector<std::size_t> cell(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      cell[i] = flat_index(positions[i]);
      ++start_[cell[i] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    members_.resize(positions.size());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < positions.size(); ++i) {
      members_[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
    }
  }

  std::array<bool, D> periodic_{};
  std::array<long, D> count_{};
  std::array<double, D> origin_{};
  std::array<double, D> inverse_size_{};
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> members_;
};

} // namespace benderlab::dem
