// benderlab analyse FILES_OR_FOLDERS... --length L --density RHO: Vs and G0 of every shot by
// every travel-time method, one summary row per file, per-step statistics of repeated shots.
// A file that fails is reported and the rest are analysed; the exit code says whether any failed.
#include "analysis_report.hpp"
#include "json_text.hpp"
#include "atomic_file.hpp"
#include "cli_checks.hpp"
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
#include <iostream>
#include <map>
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
  std::string polarity = "same";
  std::size_t shots_per_step = 1;
  bool stack = false;
  std::string table;
  std::string plots;
  bool json = false;
  TraceInput input;
  ProcessingOptions processing;

  bool keeps_analyses() const { return shots_per_step > 1 || stack; }
};

// What is kept of a shot once it is analysed: its reports, and the analysis and raw trace only
// when steps need them (a batch of 1,000 long records would otherwise hold them all in memory).
struct ShotOutcome {
  std::string name;
  std::filesystem::path folder;
  std::string error; // empty: analysed
  nlohmann::ordered_json json;
  std::string csv_row;
  std::optional<signal::ShotAnalysis> analysis;
  std::optional<signal::Trace> raw;
  std::optional<signal::AnalysisSettings> settings;
};

signal::PolarityRule polarity_rule(const std::string& name) {
  if (name == "opposite") return signal::PolarityRule::opposite_to_input;
  if (name == "either") return signal::PolarityRule::either;
  return signal::PolarityRule::same_as_input;
}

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
  s.first_main_peak.polarity = polarity_rule(a.polarity);
  if (a.window_s.size() == 2) s.window = {a.window_s[0], a.window_s[1]};
  return s;
}

// Settings that are the same for every file are checked once, as usage errors.
void check_batch_settings(const AnalyseArgs& a) {
  if (a.window_s.size() == 2) {
    const double lo = a.window_s[0], hi = a.window_s[1];
    if (!std::isfinite(lo) || lo < 0.0 || !(hi > lo))
      throw UsageError(fmt::format("--window {},{}: needs 0 <= MIN < MAX (s)", lo, hi));
  }
  a.processing.check();
}

// One PNG name per shot, unique even when two folders hold files of the same name.
std::filesystem::path plot_path(const AnalyseArgs& a, const std::filesystem::path& first_file,
                                std::map<std::string, int>& used) {
  const std::string stem = first_file.stem().string();
  const int n = ++used[stem];
  return std::filesystem::path(a.plots) / (n == 1 ? stem + ".png" : fmt::format("{}_{}.png", stem, n));
}

ShotOutcome analyse_one(const AnalyseArgs& a, const std::vector<std::filesystem::path>& files,
                        std::map<std::string, int>& plot_names) {
  ShotOutcome outcome;
  outcome.name = shot_name(files);
  outcome.folder = files.front().parent_path();
  try {
    auto options = a.input.options();
    options.min_channels = 2;
    signal::Trace raw = signal::io::read_shot(files, options);
    const signal::AnalysisSettings s = settings_for(a, raw);
    signal::ShotAnalysis analysis = signal::analyse_shot(raw, s);
    if (!a.plots.empty()) {
      // A picture that cannot be drawn does not make the numbers wrong: flag it, keep them.
      try {
        write_shot_plot({fmt::format("{}  median Vs {:.4g} m/s", files.front().filename().string(), analysis.median_vs_m_s),
                         &raw, &analysis.processed, s.input_channel, s.output_channel, pick_marks(analysis)},
                        plot_path(a, files.front(), plot_names));
      } catch (const std::exception& e) {
        analysis.flags.push_back(std::string("plot_failed: ") + e.what());
      }
    }
    outcome.json = shot_json(outcome.name, analysis);
    outcome.csv_row = summary_csv_row(outcome.name, analysis);
    if (a.keeps_analyses()) {
      outcome.analysis = std::move(analysis);
      outcome.settings = s;
      if (a.stack) outcome.raw = std::move(raw);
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
  const auto& j = o.json;
  const auto number = [](double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : std::string("-"); };
  std::string flags;
  for (const auto& f : j["flags"]) flags += (flags.empty() ? "" : " ") + f.get<std::string>();
  fmt::print("{}: Vs {} m/s, G0 {} MPa (median of methods, spread {} %), L/lambda {}, SNR {} dB{}\n", o.name,
             number(number_or_nan(j["median"]["vs_m_s"])), number(number_or_nan(j["median"]["g0_pa"]) / 1e6),
             number(number_or_nan(j["method_spread_percent"])), number(number_or_nan(j["l_over_lambda"]["input"])),
             number(number_or_nan(j["receiver_snr_db"])), flags.empty() ? "" : "  [" + flags + "]");
}

void write_table(const std::string& path, const std::vector<ShotOutcome>& outcomes) {
  std::string text = summary_csv_header() + "\n";
  for (const auto& o : outcomes) text += (o.error.empty() ? o.csv_row : summary_csv_error_row(o.name, o.error)) + "\n";
  write_file_atomically(path, text);
}

// Consecutive analysed shots of one folder (in natural file order) form a step of up to
// --shots-per-step shots; a step that cannot be summarised is reported and the others go on.
nlohmann::ordered_json summarise_steps(const AnalyseArgs& a, const std::vector<ShotOutcome>& outcomes, bool print_text) {
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  std::size_t k = 0;
  while (k < outcomes.size()) {
    std::vector<const ShotOutcome*> members;
    for (; k < outcomes.size() && members.size() < a.shots_per_step; ++k) {
      if (!members.empty() && outcomes[k].folder != members.front()->folder) break;
      if (outcomes[k].analysis) members.push_back(&outcomes[k]);
    }
    if (members.empty()) continue;
    std::vector<std::string> names;
    for (const auto* m : members) names.push_back(m->name);
    nlohmann::ordered_json j;
    try {
      std::vector<signal::ShotAnalysis> shots;
      for (const auto* m : members) shots.push_back(*m->analysis);
      const signal::AnalysisSettings& s = *members.front()->settings;
      j = step_json(names, signal::summarise_step(shots, s));
      if (a.stack && members.size() > 1) {
        std::vector<signal::Trace> raws;
        for (const auto* m : members) raws.push_back(*m->raw);
        j["stacked"] = shot_json("stack of " + std::to_string(raws.size()) + " shots", signal::analyse_shot(signal::stack(raws), s));
      }
    } catch (const std::exception& e) {
      j = {{"files", names}, {"error", e.what()}};
    }
    if (print_text) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      if (j.contains("error"))
        fmt::print("step {} ({}): FAILED: {}\n", steps.size() + 1, list, j["error"].get<std::string>());
      else
        fmt::print("step {} ({} shots: {}): mean Vs {:.4g} m/s, max-min spread {:.3g} %\n", steps.size() + 1,
                   names.size(), list, number_or_nan(j["mean_median_vs_m_s"]), number_or_nan(j["median_spread_percent"]));
    }
    steps.push_back(std::move(j));
  }
  return steps;
}

int run_analyse(const AnalyseArgs& a) {
  check_batch_settings(a);
  ShotList list = collect_shots(a.paths);
  if (list.shots.empty() && list.missing.empty()) throw std::runtime_error("no scope files found in the paths given");
  if (!a.plots.empty()) std::filesystem::create_directories(a.plots);
  std::vector<ShotOutcome> outcomes;
  for (const auto& missing : list.missing) {
    ShotOutcome o;
    o.name = missing;
    o.error = missing + ": no such file or folder";
    outcomes.push_back(std::move(o));
  }
  ProgressBar progress("analysing", list.shots.size());
  const bool show_progress = list.shots.size() >= 10;
  std::map<std::string, int> plot_names;
  for (const auto& files : list.shots) {
    outcomes.push_back(analyse_one(a, files, plot_names));
    if (show_progress) progress.advance();
  }
  if (show_progress) progress.finish();
  // A table that cannot be written (a full disk, a bad path) is one more error: the results
  // computed are printed all the same.
  std::string table_error;
  if (!a.table.empty()) {
    try {
      write_table(a.table, outcomes);
    } catch (const std::exception& e) {
      table_error = e.what();
    }
  }

  std::size_t failed = 0;
  nlohmann::ordered_json files = nlohmann::ordered_json::array(), errors = nlohmann::ordered_json::array();
  for (const auto& o : outcomes) {
    if (!a.json) print_text_row(o);
    if (o.error.empty()) {
      files.push_back(o.json);
    } else {
      std::cerr << "benderlab analyse: " << o.error << "\n";
      errors.push_back({{"file", o.name}, {"error", o.error}});
      ++failed;
    }
  }
  if (!table_error.empty()) {
    std::cerr << "benderlab analyse: " << table_error << "\n";
    errors.push_back({{"file", a.table}, {"error", table_error}});
  }
  const auto steps = a.keeps_analyses() ? summarise_steps(a, outcomes, !a.json) : nlohmann::ordered_json::array();
  if (a.json) std::cout << json_text(nlohmann::ordered_json{{"files", files}, {"errors", errors}, {"steps", steps}}) << "\n";
  if (failed) std::cerr << "benderlab analyse: " << failed << " of " << outcomes.size() << " shots failed\n";
  return failed || !table_error.empty() ? 1 : 0;
}

} // namespace

Command analyse_command() {
  return {"analyse", "Vs and G0 from real scope CSV files or folders of them, by every travel-time method",
          [](CLI::App& sub) -> Action {
            auto a = std::make_shared<AnalyseArgs>();
            sub.add_option("paths", a->paths, "Scope CSV files or folders of them")->required();
            sub.add_option("--length", a->length_m, "Travel (tip-to-tip) length L in m")->required()->check(plausible(travel_length_range));
            sub.add_option("--density", a->density_kg_m3, "Density for G0 = rho Vs^2 in kg/m3")->required()->check(plausible(soil_density_range));
            sub.add_option("--methods", a->methods, "Comma-separated travel-time methods (default: all)")
                ->delimiter(',')
                ->check(CLI::IsMember(signal::travel_time_methods()));
            sub.add_option("--system-delay", a->system_delay_s, "Known delay of the equipment in s, subtracted from every pick")
                ->check(plausible({0.0, 1.0, "s", "", "a delay in us or ms? give it in s"}));
            sub.add_option("--window", a->window_s, "Admissible travel times MIN,MAX in s")->expected(2)->delimiter(',');
            sub.add_option("--polarity", a->polarity, "Receiver wiring for the first main peak: same, opposite or either")
                ->check(CLI::IsMember({"same", "opposite", "either"}))
                ->capture_default_str();
            sub.add_option("--shots-per-step", a->shots_per_step, "Consecutive files of one folder that repeat one stress step")
                ->check(CLI::Range(std::size_t{1}, std::size_t{1000}));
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
