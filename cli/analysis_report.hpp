#pragma once
// How analysis results leave the program: JSON objects (keys kept stable for scripts), CSV
// summary rows and the pick marks of the shot plot. NaN becomes JSON null / an empty CSV cell.
#include "shot_plot.hpp"

#include "benderlab/signal/shot_analysis.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace benderlab::cli {

// {"file", "methods": {NAME: {"travel_time_s", "vs_m_s", "g0_pa", "found", ...}}, "median": {...},
//  "method_spread_percent", "input_frequency_hz", "received_frequency_hz", "l_over_lambda": {...},
//  "receiver_snr_db", "flags", "notes"}
nlohmann::json shot_json(const std::string& file, const signal::ShotAnalysis& a);
nlohmann::json step_json(const std::vector<std::string>& files, const signal::StepAnalysis& step);

// One CSV row per shot: the header, then rows whose cells follow it.
std::string summary_csv_header();
std::string summary_csv_row(const std::string& file, const signal::ShotAnalysis& a);

std::vector<PickMark> pick_marks(const signal::ShotAnalysis& a);

// A number for JSON: null when not finite.
nlohmann::json finite_or_null(double v);

} // namespace benderlab::cli
