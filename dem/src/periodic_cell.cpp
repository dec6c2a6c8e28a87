// The periodic cell of spheres (periodic_cell.hpp): the gas and what is measured on it.
#include "benderlab/dem/periodic_cell.hpp"

#include "benderlab/dem/measurements.hpp"

#include "number_text.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace benderlab::dem {
namespace {

void require_positive(double value, const char* name, const char* unit) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("cell generation: ") + name + " = " + number_text(value) + " " + unit +
                                " must be finite and > 0");
  }
}

double sphere_volume_m3(double radius_m) { return 4.0 / 3.0 * std::numbers::pi * radius_m * radius_m * radius_m; }

// Radii, largest first. Fuller: the mass finer than d is ((d^n - d_min^n) / (d_max^n - d_min^n))
// for a grading (d / d_max)^n cut at d_min; by number the density is then proportional to
// d^(n - 4), whose inverse distribution function is sampled directly.
std::vector<double> draw_radii(const SphereCellSettings& s, std::mt19937_64& random) {
  std::vector<double> radii(static_cast<std::size_t>(s.sphere_count), s.radius_m);
  if (s.smallest_radius_m > 0.0) {
    const double p = s.fuller_exponent - 3.0; // number density ~ d^(p - 1)
    const double low = std::pow(s.smallest_radius_m, p);
    const double high = std::pow(s.radius_m, p);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (double& r : radii) r = std::pow(low + u(random) * (high - low), 1.0 / p);
  }
  std::sort(radii.begin(), radii.end(), std::greater<>());
  return radii;
}

void check(const SphereCellSettings& s) {
  if (s.sphere_count < 1) {
    throw std::invalid_argument("cell generation: sphere count " + std::to_string(s.sphere_count) +
                                " must be at least 1");
  }
  require_positive(s.radius_m, "radius", "m");
  require_positive(s.density_kg_m3, "density", "kg/m^3");
  require_positive(s.void_ratio, "void ratio", "");
  if (s.smallest_radius_m != 0.0) {
    require_positive(s.smallest_radius_m, "smallest radius", "m");
    if (!(s.fuller_exponent > 0.0 && s.fuller_exponent < 3.0)) {
      // At 3 and above the number of spheres no longer falls with the size: not a grading.
      throw std::invalid_argument("cell generation: Fuller exponent " + number_text(s.fuller_exponent) +
                                  " must lie in (0, 3)");
    }
    if (!(s.smallest_radius_m < s.radius_m)) {
      throw std::invalid_argument("cell generation: smallest radius " + number_text(s.smallest_radius_m) +
                                  " m must be below the radius " + number_text(s.radius_m) + " m");
    }
  }
  if (s.charge < -1 || s.charge > 1) {
    throw std::invalid_argument("cell generation: charge " + std::to_string(s.charge) + " must be -1, 0 or 1");
  }
  if (!std::isfinite(s.gap_m)) throw std::invalid_argument("cell generation: gap must be finite");
  if (s.attempts_per_sphere < 1) throw std::invalid_argument("cell generation: attempts per sphere must be >= 1");
}

} // namespace

SceneState<3> generate_sphere_cell(const InteractionParameters& parameters, const SphereCellSettings& settings) {
  validate(parameters, false);
  check(settings);
  std::mt19937_64 random(settings.seed);
  const std::vector<double> radii = draw_radii(settings, random);
  double solid = 0.0;
  for (double r : radii) solid += sphere_volume_m3(r);
  const double side = std::cbrt((1.0 + settings.void_ratio) * solid);
  const double gap = settings.gap_m >= 0.0 ? settings.gap_m : parameters.coulomb.range_m;

  SceneState<3> scene;
  scene.parameters = parameters;
  scene.box.lower_m = Vec<3>::Zero();
  scene.box.upper_m = Vec<3>::Constant(side);
  scene.box.periodic = {true, true, true};
  std::uniform_real_distribution<double> coordinate(0.0, side);
  // Placement tests every placed sphere: O(N^2), a fraction of a second for the thesis' 400.
  for (std::size_t k = 0; k < radii.size(); ++k) {
    bool placed = false;
    for (int attempt = 0; attempt < settings.attempts_per_sphere && !placed; ++attempt) {
      const Vec<3> candidate(coordinate(random), coordinate(random), coordinate(random));
      placed = true;
      for (std::size_t j = 0; j < k && placed; ++j) {
        const double reach = radii[k] + radii[j] + gap;
        placed = minimum_image(scene.box, Vec<3>(candidate - scene.particles.position[j])).squaredNorm() >= reach * reach;
      }
      if (!placed) continue;
      SphereSpec<3> sphere;
      sphere.position_m = candidate;
      sphere.radius_m = radii[k];
      sphere.density_kg_m3 = settings.density_kg_m3;
      sphere.charge = static_cast<std::int8_t>(settings.charge);
      scene.particles.add(sphere);
    }
    if (!placed) {
      throw std::invalid_argument("cell generation: sphere " + std::to_string(k) + " of " +
                                  std::to_string(settings.sphere_count) + " found no free place in " +
                                  std::to_string(settings.attempts_per_sphere) + " attempts (void ratio " +
                                  number_text(settings.void_ratio) + ", gap " + number_text(gap) +
                                  " m): raise the void ratio or lower the gap");
    }
  }
  return scene;
}

double cell_void_ratio(const System<3>& system) {
  double solid = 0.0;
  for (double r : system.particles().radius) solid += sphere_volume_m3(r);
  return system.box().length_m().prod() / solid - 1.0;
}

CellState measure_cell(const System<3>& system) {
  CellState s;
  s.void_ratio = cell_void_ratio(system);
  s.stress_pa = average_stress(system, system.box().length_m().prod()).total();
  const Energies e = system.energies();
  s.spring_energy_j = e.normal_elastic_j + e.tangential_elastic_j + e.rolling_elastic_j;
  s.coulomb_energy_j = e.coulomb_j;
  s.kinetic_energy_j = e.kinetic_j();
  const Coordination c = coordination(system);
  const double n = static_cast<double>(system.particles().size());
  s.contacts_per_sphere = 2.0 * static_cast<double>(c.mechanical_contacts) / n;
  s.long_range_per_sphere = 2.0 * static_cast<double>(c.long_range_interactions) / n;
  return s;
}

} // namespace benderlab::dem
