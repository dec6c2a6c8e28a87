#pragma once
// Runs a compression scene (compression_scene.hpp) from the gas to the end of its oedometer path:
// gas -> isotropic compression -> relaxation -> the legs of the path, with hold points on the
// loading legs, and records the packing along the way (thesis 3.4-3.5, issue #5).
//
// Stresses are wall forces per unit area of a slab one sphere diameter (2R, largest sphere) thick,
// as dem/stages.hpp uses; sigma'z of the e-log sigma'z curve is the mean of the top and bottom
// wall stresses (the load stages stop when both have passed the target).
#include "benderlab/dem/snapshot.hpp"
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
  std::vector<LegFit> fits;               // one per leg of the path; empty when interrupted
  double initial_void_ratio = 0.0;        // e0, at the end of preparation (0 before)
  double time_step_s = 0.0;
  bool interrupted = false;               // stopped on request (CompressionControl) before the end
  // What a reader of the curve must know, one line each: an unloading that stopped short of its
  // target because the top wall lost contact (dem::StageStop::top_wall_free), with the numbers.
  std::vector<std::string> notes;
};

// Where an interrupted run stood. With a snapshot of its system (CompressionControl::on_interrupt)
// it is all resume_compression needs to go on exactly as the run would have gone on: the same
// records, milestones and fits, bit for bit (same thread count). One exception: an unloading
// interrupted while its top wall was already free counts its free steps again from the restart
// (dem::OneDimensionalSettings::free_wall_steps), so it runs up to that many steps longer.
struct CompressionCheckpoint {
  // The stage it was in, counting 0 isotropic compression, 1 relaxation, then one per stop of the
  // oedometer path: the hold points below each leg's target, then the target, leg by leg.
  std::size_t stage = 0;
  double stage_from_pa = 0.0; // a 1-D stop's controlled stress where it started (for progress only)
  CompressionResult so_far;   // records and milestones up to there
};

// Name of leg `index` of the path: "load_<n>_<target>kPa" or "unload_<n>_<target>kPa", n counting
// loads and unloads separately from 1.
std::string leg_name(const std::vector<OedometerLeg>& path, std::size_t index);

// Called now and then with the running stage and the part of it done, in [0, 1].
using CompressionProgress = std::function<void(const std::string& stage, double fraction_done)>;
// Called at every milestone with the system there (to write a snapshot or a picture).
using MilestoneCallback = std::function<void(const Milestone& milestone, const dem::System<2>& system)>;

// Stopping a run part-way (Ctrl-C, a step budget). stop_requested is asked at every progress report
// of a stage (every 200 steps in preparation, every scene.oedometer.progress_interval_steps, at most
// record_every_steps, on the path); once it says yes, on_interrupt gets the checkpoint and the
// system, between two time steps, and the run returns with `interrupted` set. checkpoint_due is
// asked at the same reports; when it says yes, on_checkpoint gets the same checkpoint and system
// and the run goes on (a periodic checkpoint that survives a hard stop: resuming from it is the
// uninterrupted run too).
struct CompressionControl {
  using CheckpointCallback = std::function<void(const CompressionCheckpoint& checkpoint, const dem::System<2>& system)>;
  std::function<bool(const dem::System<2>& system)> stop_requested;
  CheckpointCallback on_interrupt;
  std::function<bool(const dem::System<2>& system)> checkpoint_due;
  CheckpointCallback on_checkpoint;
};

// Records every scene.record_every_steps steps (in the preparation stages at the first stop check
// at or after that step, every 200 steps) and at the end of every stage. Throws dem::StageError
// when a stage reaches its step cap and std::invalid_argument for a specimen that cannot be made
// (dem::generate_gas) or a target the path cannot reach from where it stands.
CompressionResult run_compression(const CompressionScene& scene, const CompressionProgress& progress = {},
                                  const MilestoneCallback& on_milestone = {}, const CompressionControl& control = {});

// Goes on with an interrupted run of the same scene from its checkpoint and the snapshot written
// there; the result holds the records and milestones from the start. Throws std::invalid_argument
// when the checkpoint's stage is not one of the scene's or its records do not fit it.
CompressionResult resume_compression(const CompressionScene& scene, const CompressionCheckpoint& checkpoint,
                                     const dem::Snapshot<2>& snapshot, const CompressionProgress& progress = {},
                                     const MilestoneCallback& on_milestone = {},
                                     const CompressionControl& control = {});

// Runs the scene's oedometer path on a specimen prepared by an earlier run (its
// snapshot_preparation.h5): the same records, milestones and fits from the end of preparation on
// as a run of this scene from the gas would give, bit for bit, when that run prepares the same
// specimen at the same thread count (the time step and skin are the preparation's). So several
// paths can share one preparation. Throws std::invalid_argument from check_prepared_specimen.
CompressionResult compress_prepared(const CompressionScene& scene, const dem::Snapshot<2>& prepared,
                                    const std::string& source, const CompressionProgress& progress = {},
                                    const MilestoneCallback& on_milestone = {},
                                    const CompressionControl& control = {});

// The check compress_prepared makes first, for a caller that wants to refuse before it writes
// anything: throws std::invalid_argument "SOURCE: not the specimen of scene FILE: WHAT" for the
// first difference, e.g. "coulomb.stiffness_n_m is 0.5 in the prepared specimen, 40 in the scene".
// Compared: every material parameter, the time-step settings, walls against x-periodic, the
// numbers of walls, spheres and bonds, each sphere's radius, mass, rod and charge (against the gas
// the scene generates, which lists them in the same order), and that it is the end of a
// preparation (the relaxation's background damping, walls at rest: a hold point or a leg's end
// is refused). Not compared: the gas seed and void ratio, the box's shape (a tall specimen passes
// for a square scene), the preparation stages' other settings. A relaxation interrupted part-way
// (a checkpoint's snapshot) passes too: give the preparation's snapshot.
void check_prepared_specimen(const CompressionScene& scene, const dem::Snapshot<2>& prepared,
                             const std::string& source);

} // namespace benderlab::experiments
