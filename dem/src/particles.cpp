#include "benderlab/dem/particles.hpp"

#include "number_text.hpp"

#include "benderlab/dem/collision.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace benderlab::dem {
namespace {

template <int D> bool all_finite(const SphereSpec<D>& s) {
  bool spin_finite = false;
  if constexpr (D == 2) {
    spin_finite = std::isfinite(s.angular_velocity_rad_s);
  } else {
    spin_finite = s.angular_velocity_rad_s.allFinite();
  }
  return s.position_m.allFinite() && s.velocity_m_s.allFinite() && spin_finite;
}

} // namespace

template <int D> std::size_t Particles<D>::add(const SphereSpec<D>& sphere) {
  const std::size_t index = size();
  auto refuse = [index](const std::string& what) {
    std::ostringstream msg;
    msg << "sphere " << index << ": " << what;
    throw std::invalid_argument(msg.str());
  };
  if (!(sphere.radius_m > 0.0) || !std::isfinite(sphere.radius_m)) {
    refuse("radius " + number_text(sphere.radius_m) + " m must be positive and finite");
  }
  if (!(sphere.density_kg_m3 > 0.0) || !std::isfinite(sphere.density_kg_m3)) {
    refuse("density " + number_text(sphere.density_kg_m3) + " kg/m^3 must be positive and finite");
  }
  if (sphere.charge < -1 || sphere.charge > 1) {
    refuse("charge " + std::to_string(sphere.charge) + " must be -1, 0 or +1");
  }
  if (!all_finite(sphere)) refuse("position and velocities must be finite");

  const double m = sphere_mass(sphere.radius_m, sphere.density_kg_m3);
  position.push_back(sphere.position_m);
  velocity.push_back(sphere.velocity_m_s);
  force.push_back(Vec<D>::Zero());
  angular_velocity.push_back(sphere.angular_velocity_rad_s);
  torque.push_back(zero_spin<D>());
  radius.push_back(sphere.radius_m);
  mass.push_back(m);
  inverse_mass.push_back(1.0 / m);
  inverse_inertia.push_back(1.0 / (0.4 * m * sphere.radius_m * sphere.radius_m));
  rod.push_back(sphere.rod);
  charge.push_back(sphere.charge);
  return index;
}

template <int D> double Particles<D>::largest_radius() const {
  double r = 0.0;
  for (double ri : radius) r = std::max(r, ri);
  return r;
}

template struct Particles<2>;
template struct Particles<3>;

} // namespace benderlab::dem
