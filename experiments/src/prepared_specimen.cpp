// Whether a specimen prepared by an earlier run is the one a compression scene describes
// (compress_prepared, check_prepared_specimen in compression_run.hpp).
#include "benderlab/experiments/compression_run.hpp"

#include "benderlab/dem/specimen.hpp"

#include <charconv>
#include <stdexcept>

namespace benderlab::experiments {
namespace {

// The shortest text that reads back as the same double: values that differ never print alike.
std::string exact_text(double value) {
  char text[32];
  const std::to_chars_result end = std::to_chars(text, text + sizeof text, value);
  return std::string(text, end.ptr);
}

// Collects the first difference, with both values.
class Comparison {
public:
  void same(const std::string& what, double scene_value, double prepared_value) {
    if (!first_.empty() || scene_value == prepared_value) return;
    first_ = what + " is " + exact_text(prepared_value) + " in the prepared specimen, " + exact_text(scene_value) +
             " in the scene";
  }
  void same_contact(const std::string& table, const dem::ContactParameters& s, const dem::ContactParameters& p) {
    same(table + ".normal_stiffness_n_m", s.normal_stiffness_n_m, p.normal_stiffness_n_m);
    same(table + ".normal_damping_kg_s", s.normal_damping_kg_s, p.normal_damping_kg_s);
    same(table + ".tangential_stiffness_n_m", s.tangential_stiffness_n_m, p.tangential_stiffness_n_m);
    same(table + ".tangential_damping_kg_s", s.tangential_damping_kg_s, p.tangential_damping_kg_s);
    same(table + ".friction_coefficient", s.friction_coefficient, p.friction_coefficient);
    same(table + ".rolling_stiffness_n_m", s.rolling_stiffness_n_m, p.rolling_stiffness_n_m);
    same(table + ".rolling_damping_kg_s", s.rolling_damping_kg_s, p.rolling_damping_kg_s);
    same(table + ".rolling_friction_coefficient", s.rolling_friction_coefficient, p.rolling_friction_coefficient);
  }
  const std::string& first() const { return first_; }

private:
  std::string first_;
};

} // namespace

void check_prepared_specimen(const CompressionScene& scene, const dem::Snapshot<2>& prepared,
                             const std::string& source) {
  Comparison c;
  const dem::InteractionParameters& s = scene.parameters;
  const dem::InteractionParameters& p = prepared.state.parameters;
  c.same_contact("contact", s.sphere_contact, p.sphere_contact);
  c.same_contact("wall_contact", s.wall_contact, p.wall_contact);
  c.same("coulomb.stiffness_n_m", s.coulomb.stiffness_n_m, p.coulomb.stiffness_n_m);
  c.same("coulomb.range_m", s.coulomb.range_m, p.coulomb.range_m);
  c.same("bond_rest_overlap_m", s.bond_rest_overlap_m, p.bond_rest_overlap_m);
  // The preparation's realised step is kept; a scene asking for another one is not this run.
  if (scene.system.time_step_s > 0.0) {
    c.same("run.time_step_s", scene.system.time_step_s, prepared.settings.time_step_s);
  } else {
    c.same("run.time_step_fraction", scene.system.time_step_fraction, prepared.settings.time_step_fraction);
  }
  c.same("run.skin_m", scene.system.skin_m, prepared.settings.skin_m);
  // The end of a preparation, not a hold point or a leg's end: the relaxation's damping is still
  // set (the 1-D stages set theirs, 3.16e-10 kg/s by default) and every wall is at rest.
  c.same("the background damping (relaxation.background_damping_kg_s; a snapshot of the 1-D path has the "
         "oedometer's)",
         scene.relaxation.background_damping_kg_s, p.background_damping_kg_s);
  for (const dem::Wall<2>& wall : prepared.state.walls) {
    c.same("the speed of wall " + wall.name + " (m/s; a preparation ends with every wall at rest)", 0.0,
           wall.velocity_at(prepared.state.time_s));
  }

  const dem::SceneState<2> gas = dem::generate_gas(scene.parameters, scene.specimen);
  // Walled or laterally periodic (specimen.laterally_periodic); the box's shape is the snapshot's.
  c.same("the number of walls", static_cast<double>(gas.walls.size()), static_cast<double>(prepared.state.walls.size()));
  c.same("x periodic (specimen.laterally_periodic)", gas.box.periodic[0], prepared.state.box.periodic[0]);
  const dem::Particles<2>& g = gas.particles;
  const dem::Particles<2>& q = prepared.state.particles;
  c.same("the number of spheres (specimen.rods x specimen.sphere_count)", static_cast<double>(g.size()),
         static_cast<double>(q.size()));
  c.same("the number of bonds", static_cast<double>(gas.bonds.size()), static_cast<double>(prepared.state.bonds.size()));
  for (std::size_t i = 0; c.first().empty() && i < g.size(); ++i) {
    const std::string sphere = "sphere " + std::to_string(i) + "'s ";
    c.same(sphere + "radius (m)", g.radius[i], q.radius[i]);
    c.same(sphere + "mass (kg)", g.mass[i], q.mass[i]);
    c.same(sphere + "rod", g.rod[i], q.rod[i]);
    c.same(sphere + "charge (specimen.charges)", g.charge[i], q.charge[i]);
  }
  if (!c.first().empty()) {
    throw std::invalid_argument(source + ": not the specimen of scene " + scene.file.string() + ": " + c.first());
  }
}

} // namespace benderlab::experiments
