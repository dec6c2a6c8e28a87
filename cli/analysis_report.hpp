#pragma once
// How analysis results leave the program: JSON objects (keys kept stable for scripts, in a fixed
// order: methods as travel_time_methods() lists them), CSV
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
nlohmann::ordered_json shot_json(const std::string& file, const signal::ShotAnalysis& a);
nlohmann::ordered_json step_json(const std::vector<std::string>& files, const signal::StepAnalysis& step);

// One CSV row per shot: the header, then rows whose cells follow it.
std::string summary_csv_header();
std::string summary_csv_row(const std::string& file, const signal::ShotAnalysis& a);
// The row of a file that could not be analysed: its name, empty numbers, the error as its flags.
std::string summary_csv_error_row(const std::string& file, const std::string& error);

std::vector<PickMark> pick_marks(const signal::ShotAnalysis& a);

// A number for JSON: null when not finite; and back: NaN for null.
nlohmann::ordered_json finite_or_null(double v);
double number_or_nan(const nlohmann::ordered_json& v);

} // namespace benderlab::cli
