#include "disc_union_area.hpp"

#include "cell_grid.hpp"
#include "number_text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace benderlab::dem {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

using AngleInterval = std::pair<double, double>; // [begin, end] in [0, 2 pi], begin <= end

// Adds the arc [centre - half_width, centre + half_width] of a circle, split where it wraps.
void add_covered_arc(double centre, double half_width, std::vector<AngleInterval>& covered) {
  double begin = centre - half_width;
  double end = centre + half_width;
  if (begin < 0.0) {
    begin += two_pi;
    end += two_pi;
  }
  if (end <= two_pi) {
    covered.emplace_back(begin, end);
  } else {
    covered.emplace_back(begin, two_pi);
    covered.emplace_back(0.0, end - two_pi);
  }
}

// Green's theorem along the arc [a, b] of the circle (c, r): 1/2 integral of x dz - z dx with
// x = cx + r cos t, z = cz + r sin t.
double arc_integral(const Vec<2>& c, double r, double a, double b) {
  return 0.5 * (r * r * (b - a) + r * c.x() * (std::sin(b) - std::sin(a)) - r * c.y() * (std::cos(b) - std::cos(a)));
}

} // namespace

double disc_union_area(const std::vector<Vec<2>>& centres, const std::vector<double>& radii) {
  if (centres.size() != radii.size()) throw std::invalid_argument("disc union: centres and radii differ in length");
  const std::size_t n = centres.size();
  if (n == 0) return 0.0;
  double largest = 0.0;
  Vec<2> mean = Vec<2>::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    if (!(radii[i] > 0.0) || !std::isfinite(radii[i]) || !centres[i].allFinite()) {
      throw std::invalid_argument("disc union: disc " + std::to_string(i) + " has radius " +
                                  number_text(radii[i]) + " m or a non-finite centre");
    }
    largest = std::max(largest, radii[i]);
    mean += centres[i];
  }
  mean /= static_cast<double>(n);
  // Centres relative to their mean: the terms of Green's theorem then do not cancel to rounding.
  std::vector<Vec<2>> local(n);
  for (std::size_t i = 0; i < n; ++i) local[i] = centres[i] - mean;
  const CellGrid<2> grid(Box<2>{}, local, 2.0 * largest);

  double area = 0.0;
  std::vector<AngleInterval> covered;
  for (std::size_t i = 0; i < n; ++i) {
    const double ri = radii[i];
    covered.clear();
    bool hidden = false;
    grid.for_each_neighbour_cell(local[i], [&](std::uint32_t j) {
      if (hidden || j == i) return;
      const Vec<2> d = local[j] - local[i];
      const double rj = radii[j];
      const double distance = d.norm();
      if (distance >= ri + rj) return;
      // Circle i inside disc j: none of it is boundary. Of two equal discs the later one keeps it.
      if (distance <= rj - ri && (rj > ri || j > i)) {
        hidden = true;
        return;
      }
      if (distance <= ri - rj) return; // disc j inside disc i covers none of circle i
      const double cosine = (ri * ri + distance * distance - rj * rj) / (2.0 * ri * distance);
      double direction = std::atan2(d.y(), d.x());
      if (direction < 0.0) direction += two_pi;
      add_covered_arc(direction, std::acos(std::clamp(cosine, -1.0, 1.0)), covered);
    });
    if (hidden) continue;
    std::sort(covered.begin(), covered.end());
    // The free arcs are the gaps between the merged covered intervals.
    double free_from = 0.0;
    for (const AngleInterval& arc : covered) {
      if (arc.first > free_from) area += arc_integral(local[i], ri, free_from, arc.first);
      free_from = std::max(free_from, arc.second);
    }
    if (free_from < two_pi) area += arc_integral(local[i], ri, free_from, two_pi);
  }
  return area;
}

} // namespace benderlab::dem
