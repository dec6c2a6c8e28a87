#pragma once
// Peak location rules shared by the time-domain pickers and the spectrum: sub-sample refinement
// by a parabola through three samples, and the "first lobe" rule behind the first main peak.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <span>
#include <stdexcept>

#include "pick_support.hpp"

namespace benderlab::signal::detail {

// Vertex of the parabola through (-1, left), (0, centre), (1, right): its offset in samples from
// the centre, clamped to [-0.5, 0.5] (beyond that the centre sample is not the extremum; 0 for
// collinear samples), and the parabola's value there.
struct Vertex {
  double offset;
  double value;
};
Vertex parabolic_vertex(double left, double centre, double right);

struct RefinedPeak {
  double index; // fractional sample index of the vertex
  double value; // parabola value at the vertex
};
// Refines the extremum at sample i; a sample on the edge of the record is returned unrefined.
RefinedPeak refine_peak(std::span<const double> x, std::size_t i);

// Largest value(i) over the range, for values >= 0 that are not NaN (0 for an empty range). Four
// running maxima break the compare-and-select dependency chain (the compiler may not reorder a
// floating-point max reduction itself); this runs over every sample or bin of every pick.
template <class Value>
double largest(IndexRange range, Value value) {
  double lane_max[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t i = range.begin;
  for (; i + 4 <= range.end; i += 4)
    for (std::size_t lane = 0; lane < 4; ++lane)
      lane_max[lane] = std::max(lane_max[lane], value(i + lane));
  for (; i < range.end; ++i) lane_max[0] = std::max(lane_max[0], value(i));
  return std::max(std::max(lane_max[0], lane_max[1]), std::max(lane_max[2], lane_max[3]));
}

// First index of the largest value(i) over a non-empty range (values as for largest()): the
// index a scan keeping the first strict maximum finds, but found by the fast maximum and one
// search for it, since that scan's index update is a dependency chain from element to element.
// Values that are all NaN have no largest: that throws std::domain_error rather than run past the
// range.
template <class Value>
std::size_t first_largest(IndexRange range, Value value) {
  const double top = largest(range, value);
  std::size_t i = range.begin;
  while (i < range.end && value(i) != top) ++i;
  if (i == range.end) throw std::domain_error("peak search: no finite value in the range");
  return i;
}

// Largest |x| over the range (0 for an empty range).
inline double max_abs(std::span<const double> x, IndexRange range) {
  return largest(range, [x](std::size_t i) { return std::abs(x[i]); });
}

// First lobe of polarity `sign` (+1 or -1) that reaches `level` (> 0): starting at the first
// sample in the range with sign * x >= level, the lobe runs until sign * x drops to 0 or the
// range ends; returns the index of its largest sign * x, or nothing when no sample reaches
// the level. Taking the whole lobe (not the first discrete local maximum) keeps noise wiggles on
// the rising flank from being taken for the peak.
std::optional<std::size_t> first_lobe_peak(std::span<const double> x, IndexRange range,
                                           double level, int sign);

} // namespace benderlab::signal::detail
