#include <catch2/catch.hpp>

#include "dem/dem_scenes.hpp"

#include <cmath>
#include <numbers>

using namespace dem_test;

// Oblique impacts with the linear spring-dashpot and Coulomb friction, undamped in the normal
// direction (e_n = 1) so the analytic results are exact (e.g. Schaefer, Dippel & Wolf 1996):
// - sticking throughout: the slip u of the contact point oscillates at omega_t = sqrt(kt/m_t),
//   with m_t = 2/7 m (sphere on a wall; 1/7 m for two equal spheres, whose normal mass is m/2), for
//   the contact time pi/omega_n, so e_t = -u'/u = -cos(pi omega_t/omega_n);
// - sliding throughout: the friction impulse mu J_n changes u by 7/2 mu J_n / m (wall) or
//   7 mu J_n / m (pair), so e_t = -1 + 7 mu v_n / u, with v_n the relative normal speed.
namespace {

constexpr double speed_normal_m_s = 0.01; // overlap stays ~1e-5 R, so lever arms are R

// A sticking contact ends with its spring loaded, and the last step of contact applies that force
// for a whole step: an error of order omega_t dt in e_t. A step of 0.001 tc keeps it below 0.3 %.
// Sliding contacts end with the force going to zero and need no special step.
SystemSettings fine_steps() {
  SystemSettings settings;
  settings.time_step_fraction = 0.001;
  return settings;
}

InteractionParameters frictional(double kt_over_kn, double mu) {
  InteractionParameters p;
  p.sphere_contact.normal_stiffness_n_m = 1e3;
  p.sphere_contact.tangential_stiffness_n_m = kt_over_kn * 1e3;
  p.sphere_contact.friction_coefficient = mu;
  p.wall_contact = p.sphere_contact;
  return p;
}

struct Impact {
  double normal_restitution;
  double tangential_restitution;
};

// Contact-point slip velocity of sphere 0 relative to the wall or sphere 1.
template <int D> Vec<D> slip(const System<D>& system, const Vec<D>& normal, bool on_wall) {
  const auto& p = system.particles();
  Vec<D> u = p.velocity[0] + cross(p.angular_velocity[0], Vec<D>(-p.radius[0] * normal));
  if (!on_wall) u -= p.velocity[1] + cross(p.angular_velocity[1], Vec<D>(p.radius[1] * normal));
  return u - u.dot(normal) * normal;
}

Impact on_wall(const InteractionParameters& p, double tangential_speed, SystemSettings settings = {}) {
  SceneState<2> s;
  s.parameters = p;
  s.walls = {{"floor", Vec<2>(0.0, 1.0), 0.0, {}, Vec<2>::Zero()}};
  SphereSpec<2> sphere;
  sphere.radius_m = table_radius_m;
  sphere.density_kg_m3 = table_density;
  sphere.position_m = Vec<2>(0.0, 1.001 * table_radius_m);
  sphere.velocity_m_s = Vec<2>(tangential_speed, -speed_normal_m_s);
  s.particles.add(sphere);
  System<2> system(s, settings);
  const Vec<2> n(0.0, 1.0);
  const double u0 = slip(system, n, true).x();
  while (system.mechanical_contact_count() == 0) system.step();
  while (system.mechanical_contact_count() > 0) system.step();
  const auto& v = system.particles().velocity[0];
  return {v.y() / speed_normal_m_s, -slip(system, n, true).x() / u0};
}

Impact between_spheres(const InteractionParameters& p, double tangential_speed, SystemSettings settings = {}) {
  // Start touching: a longer approach would slide the spheres sideways and make the impact oblique.
  SceneState<3> s = head_on_pair<3>(p, 1e-7 * table_radius_m, speed_normal_m_s);
  s.particles.velocity[0].y() = 0.5 * tangential_speed;
  s.particles.velocity[1].y() = -0.5 * tangential_speed;
  System<3> system(s, settings);
  const Vec<3> n(-1.0, 0.0, 0.0); // from sphere 1 towards sphere 0
  const double u0 = slip(system, n, false).y();
  while (system.mechanical_contact_count() == 0) system.step();
  while (system.mechanical_contact_count() > 0) system.step();
  const auto& v = system.particles().velocity;
  return {(v[1].x() - v[0].x()) / speed_normal_m_s, -slip(system, n, false).y() / u0};
}

} // namespace

TEST_CASE("an oblique impact that sticks rebounds its slip by -cos(pi omega_t / omega_n)",
          "[dem][friction]") {
  const double kt_over_kn = 0.5;
  const double expected = -std::cos(std::numbers::pi * std::sqrt(3.5 * kt_over_kn));
  const Impact wall = on_wall(frictional(kt_over_kn, 1e4), 0.2 * speed_normal_m_s, fine_steps());
  CHECK(wall.normal_restitution == Approx(1.0).epsilon(1e-3));
  CHECK(wall.tangential_restitution == Approx(expected).epsilon(0.01));
  const Impact pair = between_spheres(frictional(kt_over_kn, 1e4), 0.2 * speed_normal_m_s, fine_steps());
  CHECK(pair.normal_restitution == Approx(1.0).epsilon(1e-3));
  CHECK(pair.tangential_restitution == Approx(expected).epsilon(0.01));
  // Thesis ratio kt = 2/7 kn makes both frequencies equal: the slip reverses fully.
  CHECK(on_wall(frictional(2.0 / 7.0, 1e4), 0.2 * speed_normal_m_s, fine_steps()).tangential_restitution ==
        Approx(1.0).epsilon(0.01));
}

TEST_CASE("an oblique impact that slides loses 7 mu v_n of its slip", "[dem][friction]") {
  const double mu = 0.1;
  const double ratio = 5.0; // tangential over normal speed
  const double expected = -1.0 + 7.0 * mu / ratio;
  const Impact wall = on_wall(frictional(2.0 / 7.0, mu), ratio * speed_normal_m_s);
  CHECK(wall.normal_restitution == Approx(1.0).epsilon(1e-3));
  CHECK(wall.tangential_restitution == Approx(expected).epsilon(0.01));
  const Impact pair = between_spheres(frictional(2.0 / 7.0, mu), ratio * speed_normal_m_s);
  CHECK(pair.normal_restitution == Approx(1.0).epsilon(1e-3));
  CHECK(pair.tangential_restitution == Approx(expected).epsilon(0.01));
}
