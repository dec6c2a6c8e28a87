// benderlab analyse FILES_OR_FOLDERS... --length L --density RHO: Vs and G0 of every shot by
// every travel-time method, one summary row per file, per-step statistics of repeated shots.
#include "analysis_report.hpp"
#include "command.hpp"
#include "processing_options.hpp"
#include "progress_bar.hpp"
#include "shot_plot.hpp"
#include "trace_input.hpp"

#include "benderlab/signal/io/shot.hpp"
#include "benderlab/signal/stacking.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace benderlab::cli {
namespace {

struct AnalyseArgs {
  std::vector<std::string> paths;
  double length_m = 0.0;
  double density_kg_m3 = 0.0;
  std::vector<std::string> methods;
  double system_delay_s = 0.0;
  std::vector<double> window_s;
  std::size_t shots_per_step = 1;
  bool stack = false;
  std::string table;
  std::string plots;
  bool json = false;
  TraceInput input;
  ProcessingOptions processing;
};

struct ShotOutcome {
  std::string name;
  std::optional<signal::Trace> raw;
  std::optional<signal::ShotAnalysis> analysis;
  std::string error;
};

signal::AnalysisSettings settings_for(const AnalyseArgs& a, const signal::Trace& trace) {
  signal::AnalysisSettings s;
  s.travel_length_m = a.length_m;
  s.density_kg_m3 = a.density_kg_m3;
  s.input_channel = a.input.resolve_input(trace);
  s.output_channel = a.input.resolve_output(trace);
  s.processing = a.processing.settings(trace, s.input_channel);
  s.input_frequency_hz = a.processing.frequency_hz;
  s.system_delay_s = a.system_delay_s;
  s.methods = a.methods;
  if (a.window_s.size() == 2) s.window = {a.window_s[0], a.window_s[1]};
  return s;
}

ShotOutcome analyse_one(const AnalyseArgs& a, const std::vector<std::filesystem::path>& files) {
  ShotOutcome outcome{shot_name(files), {}, {}, {}};
  try {
    auto options = a.input.options();
    options.min_channels = 2;
    outcome.raw = signal::io::read_shot(files, options);
    outcome.analysis = signal::analyse_shot(*outcome.raw, settings_for(a, *outcome.raw));
    if (!a.plots.empty()) {
      const auto png = std::filesystem::path(a.plots) / (files.front().stem().string() + ".png");
      const auto s = settings_for(a, *outcome.raw);
      write_shot_plot({fmt::format("{}  median Vs {:.4g} m/s", files.front().filename().string(),
                                   outcome.analysis->median_vs_m_s),
                       &*outcome.raw, &outcome.analysis->processed, s.input_channel, s.output_channel,
                       pick_marks(*outcome.analysis)},
                      png);
    }
  } catch (const std::exception& e) {
    outcome.error = e.what();
  }
  return outcome;
}

void print_text_row(const ShotOutcome& o) {
  if (!o.error.empty()) {
    fmt::print("{}: FAILED: {}\n", o.name, o.error);
    return;
  }
  const auto& a = *o.analysis;
  std::string flags;
  for (const auto& f : a.flags) flags += (flags.empty() ? "" : " ") + f;
  fmt::print("{}: Vs {:.4g} m/s, G0 {:.4g} MPa (median of methods, spread {:.3g} %), L/lambda {:.3g}, SNR {:.3g} dB{}\n",
             o.name, a.median_vs_m_s, a.median_g0_pa / 1e6, a.method_spread_percent, a.l_over_lambda_input,
             a.receiver_snr_db, flags.empty() ? "" : "  [" + flags + "]");
}

void write_table(const std::string& path, const std::vector<ShotOutcome>& outcomes) {
  const auto partial = path + ".partial";
  {
    std::ofstream out(partial);
    if (!out) throw std::runtime_error(path + ": cannot write the table");
    out << summary_csv_header() << "\n";
    for (const auto& o : outcomes)
      if (o.analysis) out << summary_csv_row(o.name, *o.analysis) << "\n";
    if (!out) throw std::runtime_error(path + ": writing the table failed");
  }
  std::filesystem::rename(partial, path);
}

// Consecutive shots (in file order) of one stress step; the last step may be shorter.
nlohmann::json summarise_steps(const AnalyseArgs& a, const std::vector<ShotOutcome>& outcomes, bool print_text) {
  nlohmann::json steps = nlohmann::json::array();
  for (std::size_t first = 0; first < outcomes.size(); first += a.shots_per_step) {
    std::vector<signal::ShotAnalysis> shots;
    std::vector<signal::Trace> raws;
    std::vector<std::string> names;
    for (std::size_t k = first; k < std::min(outcomes.size(), first + a.shots_per_step); ++k)
      if (outcomes[k].analysis) {
        shots.push_back(*outcomes[k].analysis);
        raws.push_back(*outcomes[k].raw);
        names.push_back(outcomes[k].name);
      }
    if (shots.empty()) continue;
    const auto s = settings_for(a, raws.front());
    const signal::StepAnalysis step = signal::summarise_step(shots, s);
    nlohmann::json j = step_json(names, step);
    if (a.stack && raws.size() > 1) {
      const signal::ShotAnalysis stacked = signal::analyse_shot(signal::stack(raws), s);
      j["stacked"] = shot_json("stack of " + std::to_string(raws.size()) + " shots", stacked);
    }
    if (print_text)
      fmt::print("step {} ({} shots): mean Vs {:.4g} m/s, max-min spread {:.3g} %\n", steps.size() + 1,
                 shots.size(), step.mean_median_vs_m_s, step.median_spread_percent);
    steps.push_back(std::move(j));
  }
  return steps;
}

int run_analyse(const AnalyseArgs& a) {
  const auto shots = collect_shots(a.paths);
  if (shots.empty()) throw std::runtime_error("no scope files found in the paths given");
  if (!a.plots.empty()) std::filesystem::create_directories(a.plots);
  std::vector<ShotOutcome> outcomes;
  ProgressBar progress("analysing", shots.size());
  const bool show_progress = shots.size() >= 10;
  for (const auto& files : shots) {
    outcomes.push_back(analyse_one(a, files));
    if (!outcomes.back().error.empty()) std::cerr << "benderlab analyse: " << outcomes.back().name << ": " << outcomes.back().error << "\n";
    if (show_progress) progress.advance();
  }
  if (show_progress) progress.finish();
  if (!a.table.empty()) write_table(a.table, outcomes);

  std::size_t failed = 0;
  nlohmann::json files = nlohmann::json::array(), errors = nlohmann::json::array();
  for (const auto& o : outcomes) {
    if (!a.json) print_text_row(o);
    if (o.analysis) files.push_back(shot_json(o.name, *o.analysis));
    else errors.push_back({{"file", o.name}, {"error", o.error}}), ++failed;
  }
  const nlohmann::json steps = a.shots_per_step > 1 || a.stack ? summarise_steps(a, outcomes, !a.json) : nlohmann::json::array();
  if (a.json) {
    nlohmann::json doc = {{"files", files}, {"errors", errors}, {"steps", steps}};
    std::cout << doc.dump(2) << "\n";
  }
  if (failed) std::cerr << "benderlab analyse: " << failed << " of " << outcomes.size() << " shots failed\n";
  return failed ? 1 : 0;
}

} // namespace

Command analyse_command() {
  return {"analyse", "Vs and G0 from real scope CSV files or folders of them, by every travel-time method",
          [](CLI::App& sub) -> Action {
            auto a = std::make_shared<AnalyseArgs>();
            sub.add_option("paths", a->paths, "Scope CSV files or folders of them")->required();
            sub.add_option("--length", a->length_m, "Travel (tip-to-tip) length L in m")->required()->check(CLI::PositiveNumber);
            sub.add_option("--density", a->density_kg_m3, "Density for G0 = rho Vs^2 in kg/m3")->required()->check(CLI::PositiveNumber);
            sub.add_option("--methods", a->methods, "Comma-separated travel-time methods (default: all)")
                ->delimiter(',')
                ->check(CLI::IsMember(signal::travel_time_methods()));
            sub.add_option("--system-delay", a->system_delay_s, "Known delay of the equipment in s, subtracted from every pick")
                ->check(CLI::NonNegativeNumber);
            sub.add_option("--window", a->window_s, "Admissible travel times MIN,MAX in s")->expected(2)->delimiter(',');
            sub.add_option("--shots-per-step", a->shots_per_step, "Consecutive files that repeat one stress step")
                ->check(CLI::PositiveNumber);
            sub.add_flag("--stack", a->stack, "Also analyse the average (stack) of each step's shots");
            sub.add_option("--table", a->table, "Write one CSV summary row per file to this path");
            sub.add_option("--plots", a->plots, "Write one PNG per file into this folder");
            sub.add_flag("--json", a->json, "Print one JSON object on stdout");
            a->input.add_options(sub);
            a->processing.add_options(sub);
            return [a] { return run_analyse(*a); };
          }};
}

} // namespace benderlab::cli
