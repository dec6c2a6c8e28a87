#include "benderlab/dem/time_step.hpp"

#include "number_text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace benderlab::dem {
namespace {

InteractionStiffness make_entry(std::string name, double stiffness, double effective_mass, double damping) {
  InteractionStiffness e{std::move(name), stiffness, effective_mass, damping, 0.0, 0.0, 0.0};
  e.angular_frequency_rad_s = std::sqrt(stiffness / effective_mass);
  const double zeta = damping / (2.0 * effective_mass * e.angular_frequency_rad_s);
  const double damped = zeta < 1.0 ? e.angular_frequency_rad_s * std::sqrt(1.0 - zeta * zeta)
                                   : e.angular_frequency_rad_s;
  e.collision_time_s = std::numbers::pi / damped;
  e.critical_time_step_s = 2.0 / e.angular_frequency_rad_s * (std::sqrt(1.0 + zeta * zeta) - zeta);
  return e;
}

// The lightest sphere sets every effective mass: it is the worst case for any pair.
struct LightestSphere {
  double mass_kg;
  double inertia_over_radius_sq_kg; // I / R^2 = 2/5 m
};

template <int D> LightestSphere lightest(const Particles<D>& particles) {
  LightestSphere s{particles.mass.at(0), 0.4 * particles.mass.at(0)};
  for (double m : particles.mass) s.mass_kg = std::min(s.mass_kg, m);
  s.inertia_over_radius_sq_kg = 0.4 * s.mass_kg;
  return s;
}

void add_contact_entries(std::vector<InteractionStiffness>& out, const std::string& partner,
                         const ContactParameters& c, const ContactFeatures& f, bool wall,
                         const LightestSphere& s, double background_per_mass) {
  // Two equal spheres, or one sphere on an immovable wall.
  const double bodies = wall ? 1.0 : 2.0;
  const double normal_mass = s.mass_kg / bodies;
  out.push_back(make_entry(partner + " normal contact", c.normal_stiffness_n_m, normal_mass,
                           c.normal_damping_kg_s + background_per_mass * normal_mass));
  if (f.tangential) {
    // Slip at the contact point moves the centres and turns the spheres: 1/m + R^2/I per body.
    const double slip_mass = 1.0 / (bodies * (1.0 / s.mass_kg + 1.0 / s.inertia_over_radius_sq_kg));
    out.push_back(make_entry(partner + " tangential spring", c.tangential_stiffness_n_m, slip_mass,
                             c.tangential_damping_kg_s));
  }
  if (f.rolling) {
    // Rolling displacement R_eff * angle with R_eff = R/2 (two spheres) or R (wall).
    const double lever = wall ? 1.0 : 0.5;
    const double rolling_mass = s.inertia_over_radius_sq_kg / (bodies * lever * lever);
    out.push_back(make_entry(partner + " rolling spring", c.rolling_stiffness_n_m, rolling_mass,
                             c.rolling_damping_kg_s));
  }
}

} // namespace

double TimeStepChoice::fraction_of_collision_time() const {
  return time_step_s / interactions.at(stiffest).collision_time_s;
}

template <int D>
TimeStepChoice choose_time_step(const Particles<D>& particles, const SceneStiffnessInput& scene,
                                double requested_s, double fraction) {
  if (particles.size() == 0) throw std::invalid_argument("time step: the scene has no spheres");
  if (!(fraction > 0.0 && fraction < 1.0)) {
    throw std::invalid_argument("time step: fraction of the collision time must lie in (0, 1), got " +
                                number_text(fraction));
  }
  if (!(requested_s >= 0.0) || !std::isfinite(requested_s)) {
    throw std::invalid_argument("time step: requested " + number_text(requested_s) +
                                " s must be finite and >= 0 (0 chooses it)");
  }
  const InteractionParameters& p = *scene.parameters;
  const LightestSphere s = lightest(particles);
  const double background_per_mass = p.background_damping_kg_s / s.mass_kg;
  TimeStepChoice choice;
  add_contact_entries(choice.interactions, "sphere-sphere", p.sphere_contact, scene.sphere_features, false, s,
                      background_per_mass);
  if (scene.has_walls) {
    add_contact_entries(choice.interactions, "sphere-wall", p.wall_contact, scene.wall_features, true, s,
                        background_per_mass);
  }
  if (scene.sphere_features.charges) {
    choice.interactions.push_back(make_entry("Coulombian ramp", p.coulomb.stiffness_n_m, s.mass_kg / 2.0,
                                             background_per_mass * s.mass_kg / 2.0));
  }
  if (scene.has_bonds) {
    choice.interactions.push_back(make_entry("bond", p.sphere_contact.normal_stiffness_n_m, s.mass_kg / 2.0,
                                             p.sphere_contact.normal_damping_kg_s));
  }
  for (const auto& e : choice.interactions) {
    if (!(e.angular_frequency_rad_s > 0.0) || !std::isfinite(e.angular_frequency_rad_s)) {
      throw std::invalid_argument("time step: " + e.name + " has stiffness " + number_text(e.stiffness_n_m) +
                                  " N/m; it must be positive and finite");
    }
  }
  const auto by_limit = [](const InteractionStiffness& a, const InteractionStiffness& b) {
    return a.critical_time_step_s < b.critical_time_step_s;
  };
  choice.stiffest = static_cast<std::size_t>(
      std::min_element(choice.interactions.begin(), choice.interactions.end(), by_limit) -
      choice.interactions.begin());
  double shortest_collision = choice.interactions.front().collision_time_s;
  for (const auto& e : choice.interactions) shortest_collision = std::min(shortest_collision, e.collision_time_s);

  // The default step is checked as a requested one: a heavily damped interaction (zeta >> 1) has
  // a stability limit of about 1 / (omega zeta), far below its collision time.
  const double step = requested_s == 0.0 ? fraction * shortest_collision : requested_s;
  const InteractionStiffness& worst = choice.interactions[choice.stiffest];
  if (step >= worst.critical_time_step_s) {
    std::ostringstream msg;
    msg << "time step " << step << " s is unstable (" << (requested_s == 0.0 ? "the default, " : "requested; the default would be ")
        << fraction << " x the shortest collision time " << shortest_collision << " s): the "
        << worst.name << " (k = " << worst.stiffness_n_m << " N/m, effective mass " << worst.effective_mass_kg
        << " kg, damping " << worst.damping_kg_s << " kg/s, omega = " << worst.angular_frequency_rad_s
        << " rad/s, damping ratio " << worst.damping_kg_s / (2.0 * worst.effective_mass_kg * worst.angular_frequency_rad_s)
        << ") allows at most " << worst.critical_time_step_s << " s"
        << (requested_s == 0.0 ? "; lower the damping or request a smaller time step" : "");
    throw std::invalid_argument(msg.str());
  }
  choice.time_step_s = step;
  return choice;
}

template TimeStepChoice choose_time_step(const Particles<2>&, const SceneStiffnessInput&, double, double);
template TimeStepChoice choose_time_step(const Particles<3>&, const SceneStiffnessInput&, double, double);

} // namespace benderlab::dem
