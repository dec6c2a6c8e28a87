#include <catch2/catch.hpp>

#include "dem/dem_scenes.hpp"

#include <algorithm>
#include <array>
#include <cmath>

using namespace dem_test;

namespace {

// Eight spheres of slightly different radii on a line between two walls, with scattered velocities:
// about fifty collisions in 4 us, none of them chaotic, so runs with different steps stay comparable.
SceneState<2> spheres_between_walls(bool charged) {
  InteractionParameters p;
  p.sphere_contact.normal_stiffness_n_m = 1e3;
  p.wall_contact = p.sphere_contact;
  p.coulomb = {40.0, table_radius_m}; // air, Table 3.2
  SceneState<2> s;
  s.parameters = p;
  const int count = 8;
  const double spacing = 4.0 * table_radius_m;
  s.walls = {{"left", Vec<2>(1.0, 0.0), 0.0, {}, Vec<2>::Zero()},
             {"right", Vec<2>(-1.0, 0.0), -count * spacing, {}, Vec<2>::Zero()}};
  const std::array<double, count> speeds_m_s = {3.1, -1.7, 2.2, -4.0, 0.6, 1.9, -2.8, 3.5};
  for (int k = 0; k < count; ++k) {
    SphereSpec<2> sphere;
    sphere.radius_m = table_radius_m * (1.0 + 0.05 * (k % 3 - 1));
    sphere.density_kg_m3 = table_density;
    sphere.position_m = Vec<2>((k + 0.5) * spacing, 0.0);
    sphere.velocity_m_s = Vec<2>(speeds_m_s[static_cast<std::size_t>(k)], 0.0);
    sphere.charge = charged ? 1 : 0;
    s.particles.add(sphere);
  }
  return s;
}

struct EnergyError {
  double worst_relative;
  std::size_t collisions;
};

EnergyError run_with_step(bool charged, double fraction) {
  SystemSettings settings;
  settings.time_step_fraction = fraction;
  System<2> system(spheres_between_walls(charged), settings);
  const double e0 = system.energies().total_j();
  const auto steps = static_cast<std::uint64_t>(std::lround(4e-6 / system.time_step_s()));
  EnergyError error{0.0, 0};
  std::size_t touching = 0;
  for (std::uint64_t k = 0; k < steps; ++k) {
    system.step();
    error.worst_relative = std::max(error.worst_relative, std::abs(system.energies().total_j() - e0) / e0);
    const std::size_t now = system.mechanical_contact_count();
    if (now > touching) error.collisions += now - touching;
    touching = now;
  }
  return error;
}

// Least-squares slope of log(error) against log(step).
double order_of(const std::array<double, 4>& fractions, const std::array<double, 4>& errors) {
  double mx = 0.0;
  double my = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    mx += std::log(fractions[k]) / 4.0;
    my += std::log(errors[k]) / 4.0;
  }
  double sxy = 0.0;
  double sxx = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    sxy += (std::log(fractions[k]) - mx) * (std::log(errors[k]) - my);
    sxx += (std::log(fractions[k]) - mx) * (std::log(fractions[k]) - mx);
  }
  return sxy / sxx;
}

} // namespace

// Velocity Verlet keeps the energy of a smooth system within O(dt^2) of its start. The contact and
// Coulombian laws have kinks (at delta = 0 and -delta*), so the order is a measured property here.
TEST_CASE("without dissipation energy stays within a second-order bound over many collisions",
          "[dem][energy]") {
  const std::array<double, 4> fractions = {0.04, 0.02, 0.01, 0.005};
  for (bool charged : {false, true}) {
    std::array<double, 4> worst{};
    for (std::size_t k = 0; k < 4; ++k) {
      const EnergyError e = run_with_step(charged, fractions[k]);
      worst[k] = e.worst_relative;
      CHECK(e.collisions >= (charged ? 10u : 40u));
    }
    INFO((charged ? "charged" : "uncharged") << ": worst |E - E0|/E0 = " << worst[0] << ", " << worst[1] << ", "
                                             << worst[2] << ", " << worst[3] << " at 0.04 ... 0.005 tc");
    CHECK(worst[1] < 2e-3); // the bound at the default step, 0.02 tc
    CHECK(order_of(fractions, worst) == Approx(2.0).margin(0.3));
  }
}
