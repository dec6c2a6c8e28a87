#pragma once
// Scene file of `benderlab unsat predict`: a specimen on a hanging water column, its retention
// curves, the microscale G0 model (given, or calibrated from G0 at saturation and at residual
// saturation) and the reservoir heights of a drying-wetting cycle. Format: experiments/unsat/*.toml.
#include "benderlab/models/g0_prediction.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace benderlab::cli {

struct MeasuredG0 {
  models::HydraulicPath path;
  double reservoir_height_m;
  double g0_pa;
};

struct UnsatScene {
  std::string title;
  models::Specimen specimen;
  models::RetentionModel retention;
  models::MicroscaleG0Model g0;
  double g0_sat_pa = 0.0; // the calibration points (computed from the model when it is given)
  double g0_res_pa = 0.0;
  models::ReservoirSchedule schedule;
  std::vector<MeasuredG0> measured;
};

// Throws std::runtime_error "file:line:column: ..." for a syntax error and "file: [table] key: ..."
// for a missing or non-physical value.
UnsatScene load_unsat_scene(const std::filesystem::path& file);

} // namespace benderlab::cli
