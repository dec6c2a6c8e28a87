#include "benderlab/dem/specimen.hpp"

#include "benderlab/dem/measurements.hpp"

#include "number_text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

namespace benderlab::dem {
namespace {

// Area of the lens two discs of radius R share when their centres are d apart (0 <= d <= 2R).
double lens_area_m2(double radius_m, double distance_m) {
  const double r = radius_m;
  const double d = distance_m;
  return 2.0 * r * r * std::acos(d / (2.0 * r)) - 0.5 * d * std::sqrt(4.0 * r * r - d * d);
}

void require_positive(double value, const char* name, const char* unit) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("gas generation: ") + name + " = " + number_text(value) + " " + unit +
                                " must be finite and > 0");
  }
}

// Rods all lie along x, so the closest pair of spheres of two rods is found directly: the sphere
// offsets along x are multiples of the spacing, and the best multiple is the nearest one in range.
struct AlignedRods {
  int sphere_count;
  double spacing_m;
  double contact_distance_m; // centre distance below which two spheres are too close

  double period_m = std::numeric_limits<double>::infinity(); // along x, when periodic

  bool too_close(const Vec<2>& a, const Vec<2>& b) const {
    Vec<2> d = a - b;
    if (std::isfinite(period_m)) d.x() -= period_m * std::round(d.x() / period_m); // the nearest image
    const double reach = (sphere_count - 1) * spacing_m + contact_distance_m;
    if (std::abs(d.x()) >= reach || std::abs(d.y()) >= contact_distance_m) return false;
    const double limit = sphere_count - 1;
    const double shift = std::clamp(std::round(d.x() / spacing_m), -limit, limit);
    const double dx = d.x() - shift * spacing_m;
    return dx * dx + d.y() * d.y() < contact_distance_m * contact_distance_m;
  }
};

} // namespace

bool has_side_walls(const System<2>& system) {
  const auto& walls = system.walls();
  const char* names[] = {"bottom", "top", "left", "right"};
  const bool periodic = system.box().periodic[0];
  const std::size_t expected = periodic ? 2 : 4;
  bool ok = walls.size() == expected;
  for (std::size_t w = 0; ok && w < expected; ++w) ok = walls[w].name == names[w];
  if (!ok) {
    throw std::invalid_argument("specimen: the system needs the four walls bottom, top, left, right of "
                                "specimen_box_walls (in that order), or bottom and top with a periodic x axis; it has " +
                                std::to_string(walls.size()) + " walls" + (periodic ? " and a periodic x axis" : ""));
  }
  return !periodic;
}

void require_specimen_box(const System<2>& system) { has_side_walls(system); }

SceneState<2> make_laterally_periodic(const System<2>& specimen) {
  if (!has_side_walls(specimen)) throw std::invalid_argument("specimen: it is laterally periodic already");
  SceneState<2> s = specimen.state();
  s.box.lower_m.x() = s.walls[index_of(BoxWall::left)].offset_m;
  s.box.upper_m.x() = -s.walls[index_of(BoxWall::right)].offset_m;
  s.box.periodic = {true, false};
  s.walls.resize(2); // bottom and top
  std::erase_if(s.wall_history, [](const WallHistory<2>& h) { return h.wall >= 2; });
  return s;
}

std::vector<Wall<2>> specimen_box_walls(double width_m, double height_m) {
  for (const auto& [name, length] : {std::pair{"width", width_m}, std::pair{"height", height_m}}) {
    if (!(length > 0.0) || !std::isfinite(length)) {
      throw std::invalid_argument(std::string("specimen box: ") + name + " " + number_text(length) +
                                  " m must be finite and > 0");
    }
  }
  std::vector<Wall<2>> walls(4);
  walls[index_of(BoxWall::bottom)] = {"bottom", Vec<2>(0.0, 1.0), 0.0, {}, Vec<2>::Zero()};
  walls[index_of(BoxWall::top)] = {"top", Vec<2>(0.0, -1.0), -height_m, {}, Vec<2>::Zero()};
  walls[index_of(BoxWall::left)] = {"left", Vec<2>(1.0, 0.0), 0.0, {}, Vec<2>::Zero()};
  walls[index_of(BoxWall::right)] = {"right", Vec<2>(-1.0, 0.0), -width_m, {}, Vec<2>::Zero()};
  return walls;
}

// The walls' offsets are n.x: bottom and left at +coordinate, top and right at -coordinate.
double box_width_m(const System<2>& system) {
  if (!has_side_walls(system)) return system.box().length_m().x();
  return -system.walls()[index_of(BoxWall::right)].offset_m - system.walls()[index_of(BoxWall::left)].offset_m;
}

double box_height_m(const System<2>& system) {
  require_specimen_box(system);
  return -system.walls()[index_of(BoxWall::top)].offset_m - system.walls()[index_of(BoxWall::bottom)].offset_m;
}

double box_area_m2(const System<2>& system) { return box_width_m(system) * box_height_m(system); }

double specimen_void_ratio(const System<2>& specimen) {
  if (has_side_walls(specimen)) return void_ratio(specimen.particles(), box_area_m2(specimen));
  Particles<2> whole = specimen.particles();
  whole.position = unwrapped_rod_positions(specimen.box(), whole);
  return void_ratio(whole, box_area_m2(specimen));
}

double specimen_horizontal_stress_pa(const System<2>& specimen, double thickness_m) {
  if (has_side_walls(specimen)) {
    return wall_normal_stress(specimen, index_of(BoxWall::right), box_height_m(specimen), thickness_m);
  }
  return average_stress(specimen, box_area_m2(specimen) * thickness_m).total()(0, 0);
}

double straight_rod_area_m2(int sphere_count, double radius_m, double overlap_m) {
  if (sphere_count < 1) throw std::invalid_argument("rod area: sphere count must be at least 1");
  if (!(radius_m > 0.0) || !std::isfinite(radius_m)) {
    throw std::invalid_argument("rod area: radius " + number_text(radius_m) + " m must be finite and > 0");
  }
  if (!(overlap_m >= 0.0) || !(overlap_m <= radius_m)) {
    throw std::invalid_argument("rod area: overlap " + number_text(overlap_m) + " m must lie in [0, R = " +
                                number_text(radius_m) + " m]");
  }
  const double disc = std::numbers::pi * radius_m * radius_m;
  return sphere_count * disc - (sphere_count - 1) * lens_area_m2(radius_m, 2.0 * radius_m - overlap_m);
}

SceneState<2> generate_gas(const InteractionParameters& parameters, const GasSettings& settings) {
  validate(parameters, true);
  if (settings.rod_count < 1) {
    throw std::invalid_argument("gas generation: rod count " + std::to_string(settings.rod_count) +
                                " must be at least 1");
  }
  if (settings.spheres_per_rod < 1) {
    throw std::invalid_argument("gas generation: spheres per rod " + std::to_string(settings.spheres_per_rod) +
                                " must be at least 1");
  }
  require_positive(settings.radius_m, "radius", "m");
  require_positive(settings.density_kg_m3, "density", "kg/m^3");
  require_positive(settings.void_ratio, "void ratio", "");
  if (!(settings.gap_m >= 0.0) || !std::isfinite(settings.gap_m)) {
    throw std::invalid_argument("gas generation: gap " + number_text(settings.gap_m) + " m must be finite and >= 0");
  }
  if (settings.attempts_per_rod < 1) throw std::invalid_argument("gas generation: attempts per rod must be >= 1");
  require_positive(settings.height_to_width, "height to width ratio", "");

  const double radius = settings.radius_m;
  const double overlap = parameters.bond_rest_overlap_m;
  const double rod_area = straight_rod_area_m2(settings.spheres_per_rod, radius, overlap);
  const double area = (1.0 + settings.void_ratio) * settings.rod_count * rod_area;
  const double width = std::sqrt(area / settings.height_to_width);
  const double height = settings.height_to_width * width; // equal to width for the square box

  const bool periodic = settings.laterally_periodic;
  AlignedRods rods{settings.spheres_per_rod, 2.0 * radius - overlap, 2.0 * radius + settings.gap_m};
  if (periodic) rods.period_m = width;
  const double half_span = 0.5 * (settings.spheres_per_rod - 1) * rods.spacing_m;
  const double clearance = radius + settings.gap_m; // from a sphere centre to a wall
  // A periodic rod must not meet its own image: its length plus the gap stays below the width.
  const double x_low = periodic ? (2.0 * (half_span + radius) + settings.gap_m < width ? 0.0 : 0.5 * width)
                                : clearance + half_span;
  const double z_low = clearance;
  if (!(width - x_low > x_low) || !(height - z_low > z_low)) {
    throw std::invalid_argument("gas generation: a rod of " + number_text(2.0 * (half_span + radius)) +
                                " m with gap " + number_text(settings.gap_m) + " m does not fit in the box of " +
                                number_text(width) + " x " + number_text(height) + " m (void ratio " +
                                number_text(settings.void_ratio) + ", height to width " +
                                number_text(settings.height_to_width) + ")");
  }
  std::mt19937_64 random(settings.seed);
  std::uniform_real_distribution<double> x_position(x_low, periodic ? width : width - x_low);
  std::uniform_real_distribution<double> z_position(z_low, height - z_low);

  std::vector<Vec<2>> centres;
  centres.reserve(static_cast<std::size_t>(settings.rod_count));
  while (centres.size() < static_cast<std::size_t>(settings.rod_count)) {
    bool placed = false;
    for (int attempt = 0; attempt < settings.attempts_per_rod && !placed; ++attempt) {
      const Vec<2> candidate(x_position(random), z_position(random));
      placed = std::none_of(centres.begin(), centres.end(),
                            [&](const Vec<2>& other) { return rods.too_close(candidate, other); });
      if (placed) centres.push_back(candidate);
    }
    if (!placed) {
      throw std::invalid_argument("gas generation: rod " + std::to_string(centres.size()) + " of " +
                                  std::to_string(settings.rod_count) + " found no free place in " +
                                  std::to_string(settings.attempts_per_rod) + " attempts (void ratio " +
                                  number_text(settings.void_ratio) + ", gap " + number_text(settings.gap_m) +
                                  " m): raise the void ratio or lower the gap");
    }
  }

  SceneState<2> scene;
  scene.parameters = parameters;
  scene.box.lower_m = Vec<2>::Zero();
  scene.box.upper_m = Vec<2>(width, height);
  scene.walls = specimen_box_walls(width, height);
  if (periodic) {
    scene.walls.resize(2); // bottom and top
    scene.box.periodic = {true, false};
  }
  for (const Vec<2>& centre : centres) {
    RodSpec<2> rod;
    rod.centre_m = centre;
    rod.axis = Vec<2>::UnitX();
    rod.sphere_count = settings.spheres_per_rod;
    rod.radius_m = radius;
    rod.density_kg_m3 = settings.density_kg_m3;
    rod.overlap_m = overlap;
    rod.charges = settings.charges;
    add_rod(rod, scene.particles, scene.bonds);
  }
  return scene;
}

} // namespace benderlab::dem
