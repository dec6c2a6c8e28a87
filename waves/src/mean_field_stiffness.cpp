#include "benderlab/waves/mean_field_stiffness.hpp"

#include "benderlab/dem/measurements.hpp"
#include "benderlab/dem/neighbour_list.hpp"

#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace benderlab::waves {
namespace {

using dem::Vec;

// Offset from each sphere to the centre of mass of its particle (its rod, or itself), taking the
// nearest periodic image of every rod member relative to the rod's first sphere.
std::vector<Vec<2>> offsets_to_particle_centre(const dem::System<2>& system) {
  const dem::Particles<2>& p = system.particles();
  const dem::MinimumImage<2> image(system.box());
  struct Sum {
    std::uint32_t first;
    Vec<2> weighted = Vec<2>::Zero(); // sum of m (x - x_first)
    double mass = 0.0;
  };
  std::unordered_map<std::int32_t, Sum> rods;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (p.rod[i] == dem::no_rod) continue;
    auto [it, fresh] = rods.try_emplace(p.rod[i], Sum{i});
    it->second.weighted += p.mass[i] * image(Vec<2>(p.position[i] - p.position[it->second.first]));
    it->second.mass += p.mass[i];
  }
  std::vector<Vec<2>> offset(p.size(), Vec<2>::Zero());
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (p.rod[i] == dem::no_rod) continue;
    const Sum& rod = rods.at(p.rod[i]);
    const Vec<2> centre_from_first = rod.weighted / rod.mass;
    offset[i] = centre_from_first - image(Vec<2>(p.position[i] - p.position[rod.first]));
  }
  return offset;
}

} // namespace

MeanFieldStiffness mean_field_shear_stiffness(const dem::System<2>& system, double area_m2, double thickness_m) {
  if (!(area_m2 > 0.0) || !std::isfinite(area_m2) || !(thickness_m > 0.0) || !std::isfinite(thickness_m))
    throw std::invalid_argument("mean-field stiffness: area and thickness must be finite and > 0");
  const dem::Particles<2>& p = system.particles();
  const dem::InteractionParameters& law = system.parameters();
  const dem::MinimumImage<2> image(system.box());
  const std::vector<Vec<2>> offset = offsets_to_particle_centre(system);
  MeanFieldStiffness result;
  double sum = 0.0; // N m
  for (const dem::Interaction<2>& c : dem::interactions(system)) {
    const Vec<2> separation = image(Vec<2>(p.position[c.second] - p.position[c.first]));
    const Vec<2> n = separation.normalized();
    const Vec<2> t(-n.y(), n.x());
    const Vec<2> b = separation + offset[c.second] - offset[c.first];
    double kn = 0.0, kt = 0.0;
    if (c.kind == dem::InteractionKind::mechanical) {
      kn = law.sphere_contact.normal_stiffness_n_m;
      kt = law.sphere_contact.tangential_stiffness_n_m;
      ++result.mechanical_contacts;
    } else {
      const bool like = p.charge[c.first] == p.charge[c.second];
      kn = like ? law.coulomb.stiffness_n_m : -law.coulomb.stiffness_n_m;
      ++result.long_range_springs;
      if (!like) ++result.attractive_springs;
    }
    const double normal_arm = n.x() * b.y() + n.y() * b.x();
    const double tangential_arm = t.x() * b.y() + t.y() * b.x();
    sum += 0.25 * (kn * normal_arm * normal_arm + kt * tangential_arm * tangential_arm);
  }
  result.shear_modulus_pa = sum / (area_m2 * thickness_m);
  return result;
}

} // namespace benderlab::waves
