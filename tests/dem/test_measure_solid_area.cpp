// Solid area of the projected rods and the void ratio, against closed forms and an independent
// quadrature of the union (strips along x, each strip's length found by merging chord intervals).
#include <catch2/catch.hpp>

#include "benderlab/dem/measurements.hpp"
#include "benderlab/dem/rods.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace benderlab::dem;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double radius_m = 0.5e-6;

// Area of the intersection of two discs at centre distance d (partial overlap).
double lens_area(double r1, double r2, double d) {
  const double a1 = r1 * r1 * std::acos((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1));
  const double a2 = r2 * r2 * std::acos((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2));
  const double kite = 0.5 * std::sqrt((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2));
  return a1 + a2 - kite;
}

Particles<2> discs(const std::vector<std::pair<Vec<2>, double>>& centres_and_radii) {
  Particles<2> p;
  for (const auto& [centre, radius] : centres_and_radii) {
    SphereSpec<2> s;
    s.position_m = centre;
    s.radius_m = radius;
    s.density_kg_m3 = 2605.0;
    p.add(s);
  }
  return p;
}

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n).
std::vector<std::pair<double, double>> gauss_legendre(int n) {
  std::vector<std::pair<double, double>> rule;
  for (int k = 1; k <= n; ++k) {
    double x = std::cos(pi * (k - 0.25) / (n + 0.5));
    double derivative = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0;
      double p1 = x;
      for (int m = 2; m <= n; ++m) {
        const double p2 = ((2.0 * m - 1.0) * x * p1 - (m - 1.0) * p0) / m;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    rule.emplace_back(x, 2.0 / ((1.0 - x * x) * derivative * derivative));
  }
  return rule;
}

// Length of the union of the chords the discs cut on the vertical line at x.
double union_chord_length(const Particles<2>& p, double x) {
  std::vector<std::pair<double, double>> chords;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = x - p.position[i].x();
    const double half_sq = p.radius[i] * p.radius[i] - dx * dx;
    if (half_sq <= 0.0) continue;
    const double half = std::sqrt(half_sq);
    chords.emplace_back(p.position[i].y() - half, p.position[i].y() + half);
  }
  std::sort(chords.begin(), chords.end());
  double length = 0.0;
  double reached = -std::numeric_limits<double>::infinity();
  for (const auto& [low, high] : chords) {
    if (high <= reached) continue;
    length += high - std::max(low, reached);
    reached = high;
  }
  return length;
}

// Independent reference: integral over x of the union's chord length. Between consecutive
// breakpoints (disc extremes and the x of every circle-circle intersection) the length is a sum
// of smooth terms with square-root ends; x = a + (b - a)(1 - cos t)/2 makes those smooth, so a
// 24-point Gauss rule per piece is exact to rounding.
double strip_quadrature_area(const Particles<2>& p) {
  std::vector<double> breaks;
  for (std::size_t i = 0; i < p.size(); ++i) {
    breaks.push_back(p.position[i].x() - p.radius[i]);
    breaks.push_back(p.position[i].x() + p.radius[i]);
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const Vec<2> d = p.position[j] - p.position[i];
      const double distance = d.norm();
      const double ri = p.radius[i];
      const double rj = p.radius[j];
      if (distance >= ri + rj || distance <= std::abs(ri - rj)) continue;
      const double along = (ri * ri - rj * rj + distance * distance) / (2.0 * distance);
      const double across = std::sqrt(std::max(0.0, ri * ri - along * along));
      const Vec<2> foot = p.position[i] + (along / distance) * d;
      breaks.push_back(foot.x() + across * d.y() / distance);
      breaks.push_back(foot.x() - across * d.y() / distance);
    }
  }
  std::sort(breaks.begin(), breaks.end());
  static const auto rule = gauss_legendre(24);
  double area = 0.0;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double a = breaks[k];
    const double b = breaks[k + 1];
    if (!(b > a)) continue;
    for (const auto& [node, weight] : rule) {
      const double t = 0.5 * pi * (node + 1.0); // t in [0, pi]
      const double x = a + 0.5 * (b - a) * (1.0 - std::cos(t));
      area += weight * 0.5 * pi * 0.5 * (b - a) * std::sin(t) * union_chord_length(p, x);
    }
  }
  return area;
}

} // namespace

TEST_CASE("solid area of one disc is pi R^2 and of two overlapping discs 2 pi R^2 minus the lens",
          "[dem][measurements]") {
  const double r = radius_m;
  CHECK(solid_area_m2(discs({{Vec<2>(1e-6, 2e-6), r}})) == Approx(pi * r * r).epsilon(1e-14));
  for (double d : {0.1 * r, r, 1.7 * r, 1.999 * r}) {
    const double expected = 2.0 * pi * r * r - lens_area(r, r, d);
    CHECK(solid_area_m2(discs({{Vec<2>(0.0, 0.0), r}, {Vec<2>(0.6 * d, 0.8 * d), r}})) ==
          Approx(expected).epsilon(1e-12));
  }
  const double r2 = 0.7 * r;
  const double d = 1.2 * r;
  CHECK(solid_area_m2(discs({{Vec<2>(0.0, 0.0), r}, {Vec<2>(0.0, -d), r2}})) ==
        Approx(pi * (r * r + r2 * r2) - lens_area(r, r2, d)).epsilon(1e-12));
  // Apart or touching: no overlap.
  CHECK(solid_area_m2(discs({{Vec<2>(0.0, 0.0), r}, {Vec<2>(2.0 * r, 0.0), r}})) ==
        Approx(2.0 * pi * r * r).epsilon(1e-12));
}

TEST_CASE("solid area counts a disc inside another and a repeated disc once", "[dem][measurements]") {
  const double r = radius_m;
  CHECK(solid_area_m2(discs({{Vec<2>(0.0, 0.0), r}, {Vec<2>(0.2 * r, 0.1 * r), 0.5 * r}})) ==
        Approx(pi * r * r).epsilon(1e-13));
  CHECK(solid_area_m2(discs({{Vec<2>(0.3 * r, 0.0), r}, {Vec<2>(0.3 * r, 0.0), r}, {Vec<2>(0.3 * r, 0.0), r}})) ==
        Approx(pi * r * r).epsilon(1e-13));
  CHECK(solid_area_m2(Particles<2>{}) == 0.0);
}

TEST_CASE("solid area of a straight rod of 19 spheres overlapping by R is 19 pi R^2 minus 18 lenses",
          "[dem][measurements]") {
  Particles<2> p;
  std::vector<Bond> bonds;
  RodSpec<2> rod;
  rod.centre_m = Vec<2>(3e-6, 1e-6);
  rod.axis = Vec<2>(0.6, 0.8);
  add_rod(rod, p, bonds);
  // Neighbours at distance R overlap; next-but-one neighbours at 2 R just touch: no triple overlaps.
  const double r = rod.radius_m;
  CHECK(solid_area_m2(p) == Approx(19.0 * pi * r * r - 18.0 * lens_area(r, r, r)).epsilon(1e-12));
}

TEST_CASE("solid area of bent rods matches an independent strip quadrature", "[dem][measurements]") {
  const double r = radius_m;
  // 19 discs a chord R apart on a circle of radius 4 R (a horseshoe): next-but-one neighbours
  // overlap too.
  const double bend_radius = 4.0 * r;
  const double step_angle = 2.0 * std::asin(r / (2.0 * bend_radius));
  std::vector<std::pair<Vec<2>, double>> arc;
  // The straight rod kinked by 90 degrees at its middle sphere: spheres 8 and 10 are sqrt(2) R
  // apart, so three discs overlap there.
  std::vector<std::pair<Vec<2>, double>> kinked;
  for (int k = 0; k < 19; ++k) {
    const double angle = k * step_angle;
    arc.push_back({bend_radius * Vec<2>(std::cos(angle), std::sin(angle)), r});
    kinked.push_back({k <= 9 ? Vec<2>(k * r, 0.0) : Vec<2>(9.0 * r, (k - 9) * r), r});
  }
  for (const auto& layout : {arc, kinked}) {
    const Particles<2> p = discs(layout);
    CHECK(solid_area_m2(p) == Approx(strip_quadrature_area(p)).epsilon(1e-9));
  }
  // The triple overlap at the kink is area the straight rod has and the kinked one lacks.
  const double straight = 19.0 * pi * r * r - 18.0 * lens_area(r, r, r);
  CHECK(strip_quadrature_area(discs(kinked)) < (1.0 - 1e-3) * straight);
}

TEST_CASE("solid area of a random polydisperse cloud matches an independent strip quadrature",
          "[dem][measurements]") {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::pair<Vec<2>, double>> layout;
  // 80 discs of 0.3 R to 1.5 R in a 16 R square (56 % covered): clusters of many overlapping discs.
  for (int k = 0; k < 80; ++k) {
    layout.push_back({radius_m * Vec<2>(16.0 * unit(random), 16.0 * unit(random)),
                      radius_m * (0.3 + 1.2 * unit(random))});
  }
  const Particles<2> p = discs(layout);
  CHECK(solid_area_m2(p) == Approx(strip_quadrature_area(p)).epsilon(1e-9));
}

TEST_CASE("void ratio of a square lattice of touching discs is 4 / pi - 1", "[dem][measurements]") {
  std::vector<std::pair<Vec<2>, double>> layout;
  for (int a = 0; a < 5; ++a) {
    for (int b = 0; b < 4; ++b) layout.push_back({radius_m * Vec<2>(2.0 * a + 1.0, 2.0 * b + 1.0), radius_m});
  }
  const double region = (10.0 * radius_m) * (8.0 * radius_m);
  CHECK(void_ratio(discs(layout), region) == Approx(4.0 / pi - 1.0).epsilon(1e-12));
  CHECK_THROWS_AS(void_ratio(discs(layout), 0.5 * region), std::invalid_argument);
  CHECK_THROWS_WITH(void_ratio(discs(layout), -1.0), Catch::Contains("-1 m^2"));
}
