#pragma once
// Runs a periodic cell scene (cell_scene.hpp): gas -> isotropic compression at a strain rate to
// the spring-energy target -> relaxation -> 1-D compression in z, recording the cell on the way
// (thesis Appendix B 8.2, Figures B6-B9).
#include "benderlab/experiments/cell_scene.hpp"

#include <functional>
#include <string>
#include <vector>

namespace benderlab::experiments {

struct CellRecord {
  std::string stage; // "gas", "isotropic_compression", "relaxation", "oedometer"
  std::uint64_t step = 0;
  double time_s = 0.0;
  dem::CellState state;
};

struct CellResult {
  std::vector<CellRecord> records; // in step order
  dem::CellReport isotropic;
  dem::CellReport relaxation;
  dem::CellReport oedometer;
  double time_step_s = 0.0;
};

// Called now and then with the running stage and the part of it done, in [0, 1].
using CellProgress = std::function<void(const std::string& stage, double fraction_done)>;
// Called with the system at the end of preparation ("prepared", after the relaxation) and at the
// end of the run ("compressed"), to write snapshots.
using CellMilestone = std::function<void(const std::string& name, const dem::System<3>& system)>;

// Records at the gas, about every scene.record_every_steps steps (at the first stage check after
// that many: every 200 steps in preparation, every 1000 in the oedometer stage) and at every stage
// end. Throws std::invalid_argument for a gas that cannot be made and std::runtime_error when a
// stage fails (its step cap, a cell crushed before the target).
CellResult run_cell(const CellScene& scene, const CellProgress& progress = {}, const CellMilestone& milestone = {});

} // namespace benderlab::experiments
