#include "benderlab/experiments/cell_run.hpp"

#include <utility>

namespace benderlab::experiments {

CellResult run_cell(const CellScene& scene, const CellProgress& progress, const CellMilestone& milestone) {
  dem::System<3> system(dem::generate_sphere_cell(scene.parameters, scene.cell), scene.system);
  CellResult result;
  result.time_step_s = system.time_step_s();
  std::string stage = "gas";
  const auto record = [&](const dem::System<3>& s) {
    result.records.push_back({stage, s.step_count(), s.time_s(), dem::measure_cell(s)});
  };
  // At a stage's end, unless its last check recorded that very step already.
  const auto record_end = [&](const dem::System<3>& s) {
    if (result.records.back().step != s.step_count()) record(s);
  };
  const dem::CellSampler every_so_often = [&](const dem::System<3>& s) {
    if (s.step_count() >= result.records.back().step + scene.record_every_steps) record(s);
  };
  const auto stage_progress = [&](double fraction) {
    if (progress) progress(stage, fraction);
  };
  record(system);

  stage = "isotropic_compression";
  result.isotropic = dem::compress_cell_isotropically(system, scene.isotropic, stage_progress, every_so_often);
  record_end(system);
  stage = "relaxation";
  result.relaxation = dem::relax_cell(system, scene.relaxation, stage_progress, every_so_often);
  record_end(system);
  if (milestone) milestone("prepared", system);
  stage = "oedometer";
  result.oedometer = dem::compress_cell_vertically(system, scene.oedometer, stage_progress, every_so_often);
  record_end(system);
  if (milestone) milestone("compressed", system);
  return result;
}

} // namespace benderlab::experiments
