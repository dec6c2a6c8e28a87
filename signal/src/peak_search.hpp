#pragma once
// Peak location rules shared by the time-domain pickers and the spectrum: sub-sample refinement
// by a parabola through three samples, and the "first lobe" rule behind the first main peak.
#include <cstddef>
#include <optional>
#include <span>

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

// Largest |x| over the range (0 for an empty range).
double max_abs(std::span<const double> x, IndexRange range);

// First lobe of polarity `sign` (+1 or -1) that reaches `level` (> 0): starting at the first
// sample in the range with sign * x >= level, the lobe runs until sign * x drops to 0 or the
// range ends; returns the index of its largest sign * x, or nothing when no sample reaches
// the level. Taking the whole lobe (not the first discrete local maximum) keeps noise wiggles on
// the rising flank from being taken for the peak.
std::optional<std::size_t> first_lobe_peak(std::span<const double> x, IndexRange range,
                                           double level, int sign);

} // namespace benderlab::signal::detail
