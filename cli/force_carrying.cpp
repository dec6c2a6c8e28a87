#include "force_carrying.hpp"

#include "benderlab/dem/measurements.hpp"

#include <cstdint>
#include <set>

namespace benderlab::cli {
namespace {

// A rod's id, or a negative id of its own for a sphere without a rod.
std::int64_t particle_of(const dem::Particles<2>& p, std::uint32_t i) {
  return p.rod[i] == dem::no_rod ? -1 - static_cast<std::int64_t>(i) : p.rod[i];
}

std::set<std::int64_t> loaded_particles(const dem::System<2>& specimen) {
  std::set<std::int64_t> loaded;
  for (const auto& c : dem::interactions(specimen)) {
    if (c.kind != dem::InteractionKind::mechanical) continue;
    loaded.insert(particle_of(specimen.particles(), c.first));
    loaded.insert(particle_of(specimen.particles(), c.second));
  }
  return loaded;
}

} // namespace

std::vector<bool> force_carrying_spheres(const dem::System<2>& specimen) {
  const dem::Particles<2>& p = specimen.particles();
  const std::set<std::int64_t> loaded = loaded_particles(specimen);
  std::vector<bool> carrying(p.size());
  for (std::uint32_t i = 0; i < p.size(); ++i) carrying[i] = loaded.count(particle_of(p, i)) > 0;
  return carrying;
}

double force_carrying_fraction(const dem::System<2>& specimen) {
  const dem::Particles<2>& p = specimen.particles();
  std::set<std::int64_t> all;
  for (std::uint32_t i = 0; i < p.size(); ++i) all.insert(particle_of(p, i));
  return static_cast<double>(loaded_particles(specimen).size()) / static_cast<double>(all.size());
}

} // namespace benderlab::cli
