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
