// Particle-in-volume average stress (Luding 2005; physics.md section 3 "Stress"). Each pair's force
// is recomputed from the state with the engine's contact law, with dt = 0 and copies of the
// history springs, so the System is left as it is.
#include "benderlab/dem/measurements.hpp"

#include "contact_point.hpp"
#include "number_text.hpp"

#include <cmath>
#include <stdexcept>

namespace benderlab::dem {
namespace {

template <int D> using Tensor = Eigen::Matrix<double, D, D>;

// The springs of one contact, copied so that the law may reset them without touching the run.
template <int D> struct SpringCopies {
  Vec<D> tangential = Vec<D>::Zero();
  Vec<D> rolling = Vec<D>::Zero();
};

template <int D>
SpringCopies<D> copy_springs(const std::vector<Vec<D>>& tangential, const std::vector<Vec<D>>& rolling,
                             std::size_t k) {
  SpringCopies<D> s;
  if (!tangential.empty()) s.tangential = tangential[k];
  if (!rolling.empty()) s.rolling = rolling[k];
  return s;
}

// The force on i of one contact; a measurement advances no spring (dt = 0) and works on copies.
template <int D>
Vec<D> contact_force(const ContactFeatures& f, const ContactPoint<D>& c, const ContactParameters& p,
                     double extra_normal_force_n, SpringCopies<D> springs) {
  return contact_response_for(f, c, p, extra_normal_force_n, 0.0, &springs.tangential, &springs.rolling).force_on_i;
}

template <int D> void add_pair_stresses(const System<D>& system, StressAverage<D>& sum) {
  const Particles<D>& p = system.particles();
  const NeighbourList<D>& list = system.neighbours();
  const ContactFeatures& features = system.sphere_features();
  const InteractionParameters& par = system.parameters();
  const double range = features.charges ? par.coulomb.range_m : 0.0;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    for (std::uint32_t k = list.first[i]; k < list.first[i + 1]; ++k) {
      const std::uint32_t j = list.partner[k];
      const Vec<D> branch = minimum_image(system.box(), Vec<D>(p.position[i] - p.position[j]));
      const double distance = branch.norm();
      const double touch = p.radius[i] + p.radius[j];
      if (distance >= touch + range) continue;
      const double charges = static_cast<double>(p.charge[i] * p.charge[j]);
      const double coulomb = range > 0.0 ? coulomb_force(touch - distance, charges, par.coulomb.stiffness_n_m, range)
                                         : 0.0;
      const Vec<D> coulomb_on_i = (coulomb / distance) * branch;
      sum.coulomb += branch * coulomb_on_i.transpose();
      if (distance >= touch) continue;
      const ContactPoint<D> c = sphere_contact_point<OneContact<D>>(branch, distance, p.radius[i], p.radius[j], p.velocity[i],
                                                        p.velocity[j], p.angular_velocity[i], p.angular_velocity[j]);
      const Vec<D> total = contact_force(features, c, par.sphere_contact, coulomb,
                                         copy_springs(list.tangential_spring_m, list.rolling_spring_m, k));
      sum.mechanical += branch * (total - coulomb_on_i).transpose();
    }
  }
}

template <int D> void add_bond_stresses(const System<D>& system, StressAverage<D>& sum) {
  const Particles<D>& p = system.particles();
  const ContactParameters& contact = system.parameters().sphere_contact;
  const double pull = -contact.normal_stiffness_n_m * system.parameters().bond_rest_overlap_m;
  const std::vector<Bond>& bonds = system.bonds();
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    const std::uint32_t i = bonds[b].first;
    const std::uint32_t j = bonds[b].second;
    const Vec<D> branch = minimum_image(system.box(), Vec<D>(p.position[i] - p.position[j]));
    const double distance = branch.norm();
    const ContactPoint<D> c = sphere_contact_point<OneContact<D>>(branch, distance, p.radius[i], p.radius[j], p.velocity[i],
                                                      p.velocity[j], p.angular_velocity[i], p.angular_velocity[j]);
    const Vec<D> f = contact_force(system.sphere_features(), c, contact, pull,
                                   copy_springs(system.bond_tangential_springs(), system.bond_rolling_springs(), b));
    sum.bonds += branch * f.transpose();
  }
}

template <int D> void add_wall_stresses(const System<D>& system, StressAverage<D>& sum) {
  const Particles<D>& p = system.particles();
  const ContactParameters& contact = system.parameters().wall_contact;
  for (std::size_t w = 0; w < system.walls().size(); ++w) {
    const Wall<D>& wall = system.walls()[w];
    const WallContacts<D>& near = system.wall_contacts()[w];
    const double wall_speed = wall.velocity_at(system.time_s());
    for (std::size_t k = 0; k < near.sphere.size(); ++k) {
      const std::uint32_t i = near.sphere[k];
      const double gap = wall.normal.dot(p.position[i]) - wall.offset_m;
      if (gap >= p.radius[i]) continue;
      const ContactPoint<D> c =
          wall_contact_point<D>(wall.normal, gap, p.radius[i], p.velocity[i], p.angular_velocity[i], wall_speed);
      const Vec<D> f = contact_force(system.wall_features(), c, contact, 0.0,
                                     copy_springs(near.tangential_spring_m, near.rolling_spring_m, k));
      // Branch vector from the contact point on the plane to the centre.
      const Vec<D> branch = gap * wall.normal;
      sum.mechanical += branch * f.transpose();
    }
  }
}

} // namespace

template <int D> StressAverage<D> average_stress(const System<D>& system, double volume_m3) {
  if (!(volume_m3 > 0.0) || !std::isfinite(volume_m3)) {
    throw std::invalid_argument("average stress: volume " + number_text(volume_m3) +
                                " m^3 must be positive and finite");
  }
  StressAverage<D> sum;
  add_pair_stresses(system, sum);
  add_bond_stresses(system, sum);
  add_wall_stresses(system, sum);
  sum.mechanical /= volume_m3;
  sum.coulomb /= volume_m3;
  sum.bonds /= volume_m3;
  return sum;
}

template struct StressAverage<2>;
template struct StressAverage<3>;
template StressAverage<2> average_stress(const System<2>&, double);
template StressAverage<3> average_stress(const System<3>&, double);

} // namespace benderlab::dem
