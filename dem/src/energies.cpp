// Energies and contact counts of a System: the same geometry as the force loops, read-only.
#include "benderlab/dem/system.hpp"

#include "contact_law.hpp"

#include <cmath>

namespace benderlab::dem {
namespace {

// From the solid-sphere inertia 2/5 m R^2 (particles.hpp), not 1 / inverse_inertia: a sphere
// held by a driver or probe has inverse inertia 0, and 0 / 0 would make the sum NaN.
template <int D> double kinetic_rotation(const Spin<D>& spin, double mass, double radius) {
  return 0.5 * squared_norm(spin) * 0.4 * mass * radius * radius;
}

template <int D> double spring_energy(const std::vector<Vec<D>>& springs, std::size_t k, double stiffness) {
  return springs.empty() ? 0.0 : 0.5 * stiffness * springs[k].squaredNorm();
}

} // namespace

template <int D> Energies System<D>::energies() const {
  const Particles<D>& p = state_.particles;
  const InteractionParameters& par = state_.parameters;
  const ContactParameters& c = par.sphere_contact;
  Energies e;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.translational_kinetic_j += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    e.rotational_kinetic_j += kinetic_rotation<D>(p.angular_velocity[i], p.mass[i], p.radius[i]);
  }
  const double range = sphere_features_.charges ? par.coulomb.range_m : 0.0;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    for (std::uint32_t k = neighbours_.first[i]; k < neighbours_.first[i + 1]; ++k) {
      const std::uint32_t j = neighbours_.partner[k];
      const double distance = minimum_image(state_.box, Vec<D>(p.position[i] - p.position[j])).norm();
      const double overlap = p.radius[i] + p.radius[j] - distance;
      if (overlap > 0.0) e.normal_elastic_j += 0.5 * c.normal_stiffness_n_m * overlap * overlap;
      if (range > 0.0) {
        const double product = static_cast<double>(p.charge[i] * p.charge[j]);
        e.coulomb_j += coulomb_energy(overlap, product, par.coulomb.stiffness_n_m, range);
      }
      e.tangential_elastic_j += spring_energy(neighbours_.tangential_spring_m, k, c.tangential_stiffness_n_m);
      e.rolling_elastic_j += spring_energy(neighbours_.rolling_spring_m, k, c.rolling_stiffness_n_m);
    }
  }
  for (std::size_t b = 0; b < state_.bonds.size(); ++b) {
    const Bond& bond = state_.bonds[b];
    const double distance =
        minimum_image(state_.box, Vec<D>(p.position[bond.first] - p.position[bond.second])).norm();
    const double stretch = p.radius[bond.first] + p.radius[bond.second] - distance - par.bond_rest_overlap_m;
    e.bond_j += 0.5 * c.normal_stiffness_n_m * stretch * stretch;
    if (sphere_features_.tangential) {
      e.tangential_elastic_j += spring_energy(state_.bond_tangential_spring_m, b, c.tangential_stiffness_n_m);
    }
    if (sphere_features_.rolling) {
      e.rolling_elastic_j += spring_energy(state_.bond_rolling_spring_m, b, c.rolling_stiffness_n_m);
    }
  }
  const ContactParameters& w = par.wall_contact;
  for (std::size_t wi = 0; wi < state_.walls.size(); ++wi) {
    const Wall<D>& wall = state_.walls[wi];
    const WallContacts<D>& near = wall_contacts_[wi];
    for (std::size_t k = 0; k < near.sphere.size(); ++k) {
      const std::uint32_t i = near.sphere[k];
      const double overlap = p.radius[i] - (wall.normal.dot(p.position[i]) - wall.offset_m);
      if (overlap > 0.0) e.normal_elastic_j += 0.5 * w.normal_stiffness_n_m * overlap * overlap;
      e.tangential_elastic_j += spring_energy(near.tangential_spring_m, k, w.tangential_stiffness_n_m);
      e.rolling_elastic_j += spring_energy(near.rolling_spring_m, k, w.rolling_stiffness_n_m);
    }
  }
  return e;
}

template <int D> std::size_t System<D>::mechanical_contact_count() const {
  const Particles<D>& p = state_.particles;
  std::size_t count = 0;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    for (std::uint32_t k = neighbours_.first[i]; k < neighbours_.first[i + 1]; ++k) {
      const std::uint32_t j = neighbours_.partner[k];
      const double distance = minimum_image(state_.box, Vec<D>(p.position[i] - p.position[j])).norm();
      if (distance < p.radius[i] + p.radius[j]) ++count;
    }
  }
  for (std::size_t wi = 0; wi < state_.walls.size(); ++wi) {
    for (std::uint32_t i : wall_contacts_[wi].sphere) {
      if (state_.walls[wi].normal.dot(p.position[i]) - state_.walls[wi].offset_m < p.radius[i]) ++count;
    }
  }
  return count;
}

template Energies System<2>::energies() const;
template Energies System<3>::energies() const;
template std::size_t System<2>::mechanical_contact_count() const;
template std::size_t System<3>::mechanical_contact_count() const;

} // namespace benderlab::dem
