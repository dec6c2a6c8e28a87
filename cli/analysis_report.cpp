#include "analysis_report.hpp"

#include <fmt/core.h>

#include <cmath>
#include <limits>

namespace benderlab::cli {

nlohmann::ordered_json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); }

double number_or_nan(const nlohmann::ordered_json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

nlohmann::ordered_json shot_json(const std::string& file, const signal::ShotAnalysis& a) {
  nlohmann::ordered_json methods = nlohmann::ordered_json::object();
  for (const auto& m : a.methods) {
    methods[m.pick.method] = {
        {"found", m.pick.found},
        {"travel_time_s", finite_or_null(m.travel_time_s)},
        {"vs_m_s", finite_or_null(m.vs_m_s)},
        {"g0_pa", finite_or_null(m.g0_pa)},
        {"input_time_s", finite_or_null(m.pick.input_time_s)},
        {"output_time_s", finite_or_null(m.pick.output_time_s)},
        {"polarity", m.pick.polarity},
        {"quality", finite_or_null(m.pick.quality)},
        {"note", m.pick.note},
    };
  }
  return {
      {"file", file},
      {"methods", methods},
      {"median", {{"vs_m_s", finite_or_null(a.median_vs_m_s)}, {"g0_pa", finite_or_null(a.median_g0_pa)}}},
      {"method_spread_percent", finite_or_null(a.method_spread_percent)},
      {"input_frequency_hz", finite_or_null(a.input_frequency_hz)},
      {"received_frequency_hz", finite_or_null(a.received_frequency_hz)},
      {"l_over_lambda",
       {{"input", finite_or_null(a.l_over_lambda_input)}, {"received", finite_or_null(a.l_over_lambda_received)}}},
      {"receiver_snr_db", finite_or_null(a.receiver_snr_db)},
      {"flags", a.flags},
      {"notes", a.notes},
  };
}

nlohmann::ordered_json step_json(const std::vector<std::string>& files, const signal::StepAnalysis& step) {
  nlohmann::ordered_json methods = nlohmann::ordered_json::object();
  for (const auto& m : step.methods)
    methods[m.method] = {{"shots_found", m.shots_found},
                         {"mean_vs_m_s", finite_or_null(m.mean_vs_m_s)},
                         {"spread_percent", finite_or_null(m.spread_percent)}};
  nlohmann::ordered_json j = {{"files", files},
                      {"methods", methods},
                      {"mean_median_vs_m_s", finite_or_null(step.mean_median_vs_m_s)},
                      {"median_spread_percent", finite_or_null(step.median_spread_percent)},
                      {"flags", step.flags}};
  if (step.cross_spectrum_all_shots) {
    const auto& cs = *step.cross_spectrum_all_shots;
    j["cross_spectrum_all_shots"] = {{"found", cs.pick.found},
                                     {"travel_time_s", finite_or_null(cs.pick.travel_time_s)},
                                     {"band_low_hz", finite_or_null(cs.band_low_hz)},
                                     {"band_high_hz", finite_or_null(cs.band_high_hz)},
                                     {"mean_coherence", finite_or_null(cs.mean_coherence)},
                                     {"note", cs.pick.note}};
  }
  return j;
}

namespace {
std::string cell(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string(); }

std::string csv_quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
} // namespace

std::string summary_csv_header() {
  std::string h = "file,median_vs_m_s,median_g0_pa,method_spread_percent,input_frequency_hz,"
                  "received_frequency_hz,l_over_lambda_input,l_over_lambda_received,receiver_snr_db";
  for (const auto& m : signal::travel_time_methods()) h += fmt::format(",{0}_travel_time_s,{0}_vs_m_s", m);
  return h + ",flags";
}

std::string summary_csv_row(const std::string& file, const signal::ShotAnalysis& a) {
  std::string row = csv_quoted(file);
  for (double v : {a.median_vs_m_s, a.median_g0_pa, a.method_spread_percent, a.input_frequency_hz,
                   a.received_frequency_hz, a.l_over_lambda_input, a.l_over_lambda_received, a.receiver_snr_db})
    row += fmt::format(",{}", cell(v));
  for (const auto& name : signal::travel_time_methods()) {
    double t = NAN, vs = NAN;
    for (const auto& m : a.methods)
      if (m.pick.method == name) t = m.travel_time_s, vs = m.vs_m_s;
    row += fmt::format(",{},{}", cell(t), cell(vs));
  }
  std::string flags;
  for (const auto& f : a.flags) flags += fmt::format("{}{}", flags.empty() ? "" : ";", f);
  return fmt::format("{},{}", row, csv_quoted(flags));
}

namespace {
// Where lag-based picks are drawn from: the input instant of the first picker that has one (the
// first main peak when it ran), else the trigger.
double reference_input_time(const signal::ShotAnalysis& a) {
  for (const auto& m : a.methods)
    if (m.pick.found && std::isfinite(m.pick.input_time_s)) return m.pick.input_time_s;
  return a.processed.source().trigger_time_s.value_or(0.0);
}
} // namespace

std::string summary_csv_error_row(const std::string& file, const std::string& error) {
  const std::size_t numbers = 8 + 2 * signal::travel_time_methods().size();
  return fmt::format("{}{},{}", csv_quoted(file), std::string(numbers, ','), csv_quoted("error: " + error));
}

std::vector<PickMark> pick_marks(const signal::ShotAnalysis& a) {
  const double reference = reference_input_time(a);
  std::vector<PickMark> marks;
  for (const auto& m : a.methods) {
    if (!m.pick.found) continue;
    // Lag-based methods have no instant of their own: mark them at the reference input instant
    // shifted by their travel time, where a reader would look for the arrival.
    double in = m.pick.input_time_s, out = m.pick.output_time_s;
    if (!std::isfinite(out)) {
      in = reference;
      out = in + m.pick.travel_time_s;
    }
    marks.push_back({fmt::format("{} {:.4g} m/s", m.pick.method, m.vs_m_s), in, out});
  }
  return marks;
}

} // namespace benderlab::cli
