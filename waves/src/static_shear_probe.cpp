#include "benderlab/waves/static_shear_probe.hpp"

#include "benderlab/dem/energies.hpp"
#include "held_layers.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>

namespace benderlab::waves {
namespace {

using Ids = std::vector<std::uint32_t>;

void check(const dem::SceneState<2>& state, const Ids& bottom, const Ids& top, double width, double thickness,
           const StaticProbeSettings& s) {
  if (bottom.empty() || top.empty()) throw std::invalid_argument("static shear probe: a held layer is empty");
  std::set<std::uint32_t> seen(bottom.begin(), bottom.end());
  for (std::uint32_t i : top) {
    if (i >= state.particles.size()) throw std::invalid_argument("static shear probe: sphere " + std::to_string(i) + " does not exist");
    if (seen.count(i)) throw std::invalid_argument("static shear probe: sphere " + std::to_string(i) + " is in both layers");
  }
  for (std::uint32_t i : bottom)
    if (i >= state.particles.size()) throw std::invalid_argument("static shear probe: sphere " + std::to_string(i) + " does not exist");
  if (!(mean_height_m(state.particles, top) > mean_height_m(state.particles, bottom)))
    throw std::invalid_argument("static shear probe: the top layer is not above the bottom layer");
  if (!(width > 0.0) || !(thickness > 0.0) || !std::isfinite(width) || !std::isfinite(thickness))
    throw std::invalid_argument("static shear probe: width and thickness must be finite and > 0 m");
  if (!(s.shear_strain > 0.0) || !std::isfinite(s.shear_strain))
    throw std::invalid_argument("static shear probe: the strain must be finite and > 0");
}

struct Relaxed {
  double top_force_x_n = 0.0;
  std::uint64_t steps = 0;
  bool converged = false;
};

double spring_energy_j(const dem::Energies& e) {
  return e.normal_elastic_j + e.tangential_elastic_j + e.rolling_elastic_j + e.bond_j;
}

void release(dem::Particles<2>& p, std::uint32_t i) {
  p.inverse_mass[i] = 1.0 / p.mass[i];
  p.inverse_inertia[i] = 1.0 / (0.4 * p.mass[i] * p.radius[i] * p.radius[i]);
  p.velocity[i].setZero();
  p.angular_velocity[i] = 0.0;
}

// Shears by `strain` and relaxes: for `settings.ramp_steps` every sphere is held and moved with
// v_x = rate (z - z_bottom), so the contact springs load with the affine field (the tangential
// springs follow the relative motion, not the positions); then the spheres between the layers are
// released and relax. With `steps` = 0 until the kinetic energy is below kinetic_to_elastic of
// the spring energy the shear added, else for exactly that many steps (the reference run).
Relaxed shear_and_relax(dem::SceneState<2> state, const dem::SystemSettings& settings, const Ids& bottom,
                        const Ids& top, double strain, std::uint64_t steps, const StaticProbeSettings& s,
                        const std::function<void(double)>& done) {
  // The drag damps translations only; rotations need the contact dashpots, which change the
  // path to equilibrium but not the equilibrium itself. Zero ones get 0.2 sqrt(k m).
  const dem::Particles<2>& p0 = state.particles;
  const double lightest = *std::min_element(p0.mass.begin(), p0.mass.end());
  dem::ContactParameters& c = state.parameters.sphere_contact;
  if (c.normal_damping_kg_s == 0.0) c.normal_damping_kg_s = 0.2 * std::sqrt(c.normal_stiffness_n_m * lightest);
  if (c.tangential_damping_kg_s == 0.0) c.tangential_damping_kg_s = 0.2 * std::sqrt(c.tangential_stiffness_n_m * lightest);
  double drag = s.background_damping_kg_s;
  if (drag == 0.0) drag = std::sqrt(c.normal_stiffness_n_m * lightest) / 20.0;
  state.parameters.background_damping_kg_s = drag;
  const double base = mean_height_m(p0, bottom);
  // The held layers take the place of the bottom and top walls; a wall left there would hold the
  // top layer by its own tangential spring and add that force to the one measured.
  std::erase_if(state.walls, [](const dem::Wall<2>& w) { return w.name == "top" || w.name == "bottom"; });
  state.wall_history.clear();
  dem::System<2> system(std::move(state), settings);
  dem::Particles<2>& p = system.mutable_particles();
  const double initial_springs = spring_energy_j(system.energies());

  const double rate = strain / (static_cast<double>(s.ramp_steps) * system.time_step_s()); // 1/s
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    hold(p, i);
    p.velocity[i].x() = rate * (p.position[i].y() - base);
  }
  system.run(s.ramp_steps);
  std::set<std::uint32_t> held(bottom.begin(), bottom.end());
  held.insert(top.begin(), top.end());
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (held.count(i)) hold(p, i);
    else release(p, i);
  }

  Relaxed r;
  while (steps == 0 ? r.steps < s.max_steps : r.steps < steps) {
    const std::uint64_t n = steps == 0 ? s.check_interval_steps : std::min(s.check_interval_steps, steps - r.steps);
    system.run(n);
    r.steps += n;
    if (done) done(static_cast<double>(r.steps) / static_cast<double>(steps == 0 ? s.max_steps : steps));
    if (steps != 0) continue;
    const dem::Energies e = system.energies();
    const double added = std::abs(spring_energy_j(e) - initial_springs);
    if (e.kinetic_j() < s.kinetic_to_elastic * added) {
      r.converged = true;
      break;
    }
  }
  for (std::uint32_t i : top) r.top_force_x_n += system.particles().force[i].x();
  return r;
}

} // namespace

StaticProbeResult static_shear_probe(const dem::SceneState<2>& state, const dem::SystemSettings& system,
                                     const Ids& bottom, const Ids& top, double width_m, double thickness_m,
                                     const StaticProbeSettings& s, const ProbeProgress& progress) {
  check(state, bottom, top, width_m, thickness_m, s);
  // The sheared run is the first half of the work at most (it may stop before its cap), the
  // reference run of as many steps the second.
  const auto half = [&](double offset) {
    return [&progress, offset](double f) {
      if (progress) progress(offset + 0.5 * f);
    };
  };
  const Relaxed after = shear_and_relax(state, system, bottom, top, s.shear_strain, 0, s, half(0.0));
  const Relaxed before = shear_and_relax(state, system, bottom, top, 0.0, after.steps, s, half(0.5));
  const double area = width_m * thickness_m;
  StaticProbeResult result;
  // The spheres below pull the top layer back: tau = -F_x / area.
  result.stress_before_pa = -before.top_force_x_n / area;
  result.stress_after_pa = -after.top_force_x_n / area;
  result.shear_modulus_pa = (result.stress_after_pa - result.stress_before_pa) / s.shear_strain;
  result.steps = after.steps;
  result.converged = after.converged;
  return result;
}

} // namespace benderlab::waves
