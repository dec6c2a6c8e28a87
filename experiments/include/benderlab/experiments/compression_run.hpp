#pragma once
// Runs a compression scene (compression_scene.hpp) from the gas to the end of its oedometer path:
// gas -> isotropic compression -> relaxation -> the legs of the path, with hold points on the
// loading legs, and records the packing along the way (thesis 3.4-3.5, issue #5).
//
// Stresses are wall forces per unit area of a slab one sphere diameter (2R, largest sphere) thick,
// as dem/stages.hpp uses; sigma'z of the e-log sigma'z curve is the mean of the top and bottom
// wall stresses (the load stages stop when both have passed the target).
#include "benderlab/experiments/compression_scene.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace benderlab::experiments {

// The state of the packing at one step. Stresses compression positive (Pa).
struct CompressionRecord {
  std::string stage;                 // "gas", "isotropic_compression", "relaxation", or a leg's name
  std::uint64_t step = 0;
  double time_s = 0.0;
  double void_ratio = 0.0;           // exact union of the sphere discs (dem::void_ratio)
  double top_stress_pa = 0.0;
  double bottom_stress_pa = 0.0;
  double vertical_stress_pa = 0.0;   // sigma'z: the mean of top and bottom
  double horizontal_stress_pa = 0.0; // right wall
  double average_stress_zz_pa = 0.0; // particle-in-volume average over the box (dem::average_stress)
  double average_stress_xx_pa = 0.0;
  double mechanical_per_rod = 0.0;   // rods touched per rod (dem::coordination)
  double long_range_per_rod = 0.0;   // rods interacting at long range only, per rod
  std::size_t edge_to_face_contacts = 0;
  double kinetic_j = 0.0;
  double elastic_j = 0.0;            // springs, bonds and the Coulombian potential
};

// A state worth keeping: the end of preparation ("preparation", after relaxation), each hold point
// ("hold_<stress>kPa") and the end of each leg (its name, e.g. "load_1_100kPa", "unload_1_10kPa").
enum class MilestoneKind { preparation, hold, load_end, unload_end };
struct Milestone {
  std::string name;
  MilestoneKind kind = MilestoneKind::preparation;
  std::size_t record = 0; // index of the record taken there
};

// Cc on a loading leg, Cs on an unloading one: dem::fit_e_log_stress through the leg's records
// (and the record where it started) with sigma'z in [low_pa, high_pa]. A loading leg is fitted over
// its stresses above the largest earlier leg end (the virgin part: the pre-consolidation stress is
// passed), an unloading one over all its positive stresses. `fitted` is false, with `why_not`, when
// fewer than two distinct stresses fall in the range.
struct LegFit {
  std::string leg;
  LegDirection direction = LegDirection::load;
  bool fitted = false;
  double index = 0.0; // Cc or Cs
  double low_pa = 0.0;
  double high_pa = 0.0;
  std::size_t points = 0;
  std::string why_not;
};

struct CompressionResult {
  std::vector<CompressionRecord> records; // in step order
  std::vector<Milestone> milestones;      // in step order
  std::vector<LegFit> fits;               // one per leg of the path
  double initial_void_ratio = 0.0;        // e0, at the end of preparation
  double time_step_s = 0.0;
};

// Name of leg `index` of the path: "load_<n>_<target>kPa" or "unload_<n>_<target>kPa", n counting
// loads and unloads separately from 1.
std::string leg_name(const std::vector<OedometerLeg>& path, std::size_t index);

// Called now and then with the running stage and the part of it done, in [0, 1].
using CompressionProgress = std::function<void(const std::string& stage, double fraction_done)>;
// Called at every milestone with the system there (to write a snapshot or a picture).
using MilestoneCallback = std::function<void(const Milestone& milestone, const dem::System<2>& system)>;

// Records every scene.record_every_steps steps (in the preparation stages at the first stop check
// at or after that step, every 200 steps) and at the end of every stage. Throws dem::StageError
// when a stage reaches its step cap and std::invalid_argument for a specimen that cannot be made
// (dem::generate_gas) or a target the path cannot reach from where it stands.
CompressionResult run_compression(const CompressionScene& scene, const CompressionProgress& progress = {},
                                  const MilestoneCallback& on_milestone = {});

} // namespace benderlab::experiments
