#pragma once
// A scene run from start to end with its history recorded: every record_every_steps steps (and at
// the first and the last step) the time and the energies, and for a two-sphere scene the overlap
// of spheres 0 and 1 and the normal force between them (thesis Appendix B, Figures B1-B4).
#include "benderlab/dem/energies.hpp"
#include "benderlab/experiments/dem_scene.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace benderlab::experiments {

struct DemSample {
  double time_s = 0.0;
  std::uint64_t step = 0;
  dem::Energies energies;
  // Two-sphere scenes only (NaN otherwise). Overlap delta = R0 + R1 - |x1 - x0| (m; negative is a
  // gap). Normal force: the force on sphere 1 along the unit vector from sphere 0 to sphere 1 (N;
  // positive pushes the spheres apart). With two spheres and no walls the force on sphere 1 is the
  // pair force alone (plus the background drag -Gamma v when the scene has one), and its part
  // along the centre line is the mechanical plus the Coulombian normal force.
  double overlap_m = std::numeric_limits<double>::quiet_NaN();
  double normal_force_n = std::numeric_limits<double>::quiet_NaN();
};

struct DemRecording {
  double time_step_s = 0.0;
  std::uint64_t steps = 0;
  std::string stiffest_interaction; // the interaction that limits the time step
  bool two_spheres = false;         // exactly two spheres and no walls
  std::vector<DemSample> samples;
  // Two-sphere scenes: when the overlap first turned positive and when it next fell back to zero,
  // interpolated linearly between steps (s); empty when that did not happen within the run.
  std::optional<double> contact_start_s;
  std::optional<double> contact_end_s;
  double largest_overlap_m = std::numeric_limits<double>::quiet_NaN(); // over every step
  DemState final_state; // the whole state after the last step (with contact history)
};

using RunProgress = std::function<void(std::uint64_t steps_done, std::uint64_t steps_total)>;

// Throws SceneError "file: what" when the engine refuses the scene (an unstable time step, a
// periodic axis too short, ...) and std::runtime_error "file: run stopped ..." when the run
// becomes unstable. `progress`, when given, is called a few hundred times over the run.
DemRecording record_dem_run(const DemScene& scene, const RunProgress& progress = {});

// CSV with the units in the header names, one row per sample, numbers in shortest round-trip
// form; the overlap_m and normal_force_n columns only for two-sphere scenes.
std::string recording_csv(const DemRecording& recording);

} // namespace benderlab::experiments
