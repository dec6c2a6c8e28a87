#include "peak_search.hpp"

#include <algorithm>
#include <cmath>

namespace benderlab::signal::detail {

Vertex parabolic_vertex(double left, double centre, double right) {
  const double curvature = left - 2.0 * centre + right;
  const double offset =
      curvature == 0.0 ? 0.0 : std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5);
  return {offset, centre - 0.25 * (left - right) * offset};
}

RefinedPeak refine_peak(std::span<const double> x, std::size_t i) {
  if (i == 0 || i + 1 >= x.size()) return {static_cast<double>(i), x[i]};
  const Vertex vertex = parabolic_vertex(x[i - 1], x[i], x[i + 1]);
  return {static_cast<double>(i) + vertex.offset, vertex.value};
}

double max_abs(std::span<const double> x, IndexRange range) {
  // Four running maxima break the compare-and-select dependency chain (the compiler may not
  // reorder a floating-point max reduction itself); this runs on every sample of every pick.
  double largest[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t i = range.begin;
  for (; i + 4 <= range.end; i += 4)
    for (std::size_t lane = 0; lane < 4; ++lane)
      largest[lane] = std::max(largest[lane], std::abs(x[i + lane]));
  for (; i < range.end; ++i) largest[0] = std::max(largest[0], std::abs(x[i]));
  return std::max(std::max(largest[0], largest[1]), std::max(largest[2], largest[3]));
}

std::optional<std::size_t> first_lobe_peak(std::span<const double> x, IndexRange range,
                                           double level, int sign) {
  const double s = sign;
  std::size_t i = range.begin;
  while (i < range.end && s * x[i] < level) ++i;
  if (i == range.end) return std::nullopt;
  std::size_t peak = i;
  for (; i < range.end && s * x[i] > 0.0; ++i)
    if (s * x[i] > s * x[peak]) peak = i;
  return peak;
}

} // namespace benderlab::signal::detail
