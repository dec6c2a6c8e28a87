// benderlab wave-error --output DIR: numerical error of the virtual bender test against its run
// time on a lattice with an analytic Vs (issue #6): the time-step fraction, the sampling and the
// specimen height are varied one at a time around the defaults (0.02 of the collision time, 50
// samples per period, 160 rows). Writes DIR/wave_error.csv and DIR/wave_error.png, prints a
// Markdown table. The study takes about a minute.
#include "atomic_file.hpp"
#include "command.hpp"
#include "xy_plot.hpp"

#include "benderlab/waves/lattice_bender_test.hpp"
#include "benderlab/waves/virtual_shot_analysis.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>

namespace benderlab::cli {
namespace {

struct WaveErrorArgs {
  std::string lattice = "square";
  std::string output = "wave-error";
};

struct Case {
  std::string varied; // "time_step_fraction", "samples_per_period" or "rows"
  double value;
  double fraction = 0.02;
  int samples = 50;
  int rows = 160;
};

struct Row {
  Case c;
  double wall_s;
  std::uint64_t steps;
  std::map<std::string, double> error_percent; // per method, arrival fit against theory
};

const std::vector<std::string> reported = {"first_main_peak", "cross_correlation_global", "cross_spectrum_phase"};

Row run_case(const Case& c, waves::LatticeKind kind) {
  waves::LatticeBenderPlan plan = waves::plan_lattice_bender_test(waves::clay_sphere_lattice(kind, c.rows), 4.0, c.rows);
  plan.test.samples_per_period = c.samples;
  dem::SystemSettings system;
  system.time_step_fraction = c.fraction;
  const auto start = std::chrono::steady_clock::now();
  const waves::VirtualShot shot = waves::run_bender_test(plan.lattice.state, system, plan.test);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto analysis = waves::analyse_virtual_shot(
      shot, plan.test.receivers, waves::virtual_analysis_settings(plan.density_kg_m3, plan.test.pulse.frequency_hz));
  Row row{c, wall, shot.steps, {}};
  for (const auto& fit : analysis.fits) row.error_percent[fit.method] = 100.0 * (fit.vs_m_s / plan.theory_vs_m_s - 1.0);
  return row;
}

std::vector<Case> cases() {
  std::vector<Case> list;
  for (double f : {0.005, 0.01, 0.02, 0.05, 0.1, 0.2}) list.push_back({"time_step_fraction", f, f});
  for (int n : {20, 50, 200}) list.push_back({"samples_per_period", static_cast<double>(n), 0.02, n});
  for (int r : {64, 160, 320, 640}) list.push_back({"rows", static_cast<double>(r), 0.02, 50, r});
  return list;
}

int run(const WaveErrorArgs& a) {
  const waves::LatticeKind kind = a.lattice == "square" ? waves::LatticeKind::square : waves::LatticeKind::hexagonal;
  std::vector<Row> rows;
  for (const Case& c : cases()) {
    rows.push_back(run_case(c, kind));
    fmt::print(stderr, "wave-error: {} = {:g} done in {:.2f} s\n", c.varied, c.value, rows.back().wall_s);
  }
  std::string csv = "varied,value,time_step_fraction,samples_per_period,rows,steps,wall_time_s";
  for (const auto& m : reported) csv += "," + m + "_error_percent";
  csv += "\n";
  fmt::print("| varied | value | steps | wall time (s) |");
  for (const auto& m : reported) fmt::print(" {} error (%) |", m);
  std::string rule = "\n|---|---|---|---|";
  for (std::size_t k = 0; k < reported.size(); ++k) rule += "---|";
  fmt::print("{}\n", rule);
  std::map<std::string, XySeries> series;
  for (const Row& r : rows) {
    csv += fmt::format("{},{:g},{:g},{},{},{},{:.4f}", r.c.varied, r.c.value, r.c.fraction, r.c.samples, r.c.rows,
                       r.steps, r.wall_s);
    fmt::print("| {} | {:g} | {} | {:.2f} |", r.c.varied, r.c.value, r.steps, r.wall_s);
    for (const auto& m : reported) {
      csv += fmt::format(",{:.5f}", r.error_percent.at(m));
      fmt::print(" {:+.3f} |", r.error_percent.at(m));
    }
    csv += "\n";
    fmt::print("\n");
    XySeries& s = series[r.c.varied];
    s.label = "varying " + r.c.varied + " (cross-correlation)";
    s.markers = true;
    s.x.push_back(std::log10(r.wall_s));
    s.y.push_back(std::log10(std::max(1e-4, std::abs(r.error_percent.at("cross_correlation_global")))));
  }
  const std::filesystem::path dir(a.output);
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "wave_error.csv", csv);
  std::vector<XySeries> plotted;
  for (auto& [name, s] : series) plotted.push_back(s);
  write_xy_plot({a.lattice + " lattice: Vs error against run time", "log10(wall time / 1 s)",
                 "log10(|Vs error| / 1 %)", plotted},
                dir / "wave_error.png");
  fmt::print("wrote {}\nwrote {}\n", (dir / "wave_error.csv").string(), (dir / "wave_error.png").string());
  return 0;
}

} // namespace

Command wave_error_command() {
  return {"wave-error", "Study: virtual bender test Vs error against run time on a lattice with analytic Vs",
          [](CLI::App& sub) -> Action {
            auto a = std::make_shared<WaveErrorArgs>();
            sub.add_option("--lattice", a->lattice, "square or hexagonal")
                ->capture_default_str()
                ->check(CLI::IsMember({"square", "hexagonal"}));
            sub.add_option("--output", a->output, "Folder for wave_error.csv and wave_error.png")->capture_default_str();
            return [a] { return run(*a); };
          }};
}

} // namespace benderlab::cli
