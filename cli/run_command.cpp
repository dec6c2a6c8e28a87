// benderlab run: the main job. The DEM engine and the virtual bender test are not built yet
// (issues dem/ and waves/), so this analyses a built-in synthetic bender shot of known travel
// time with the same signal pipeline that real and virtual traces go through, and says so.
#include "analysis_report.hpp"
#include "command.hpp"
#include "shot_plot.hpp"

#include "benderlab/signal/shot_analysis.hpp"
#include "benderlab/signal/synthetic_shot.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace benderlab::cli {
namespace {

constexpr const char* stand_in_note =
    "benderlab run: the DEM virtual bender-element test is not available yet (issues dem/ and "
    "waves/); analysing the built-in SYNTHETIC shot instead";

struct RunArgs {
  bool json = false;
  std::string plot;
};

// The built-in shot: a 5 kHz one-period sine (the thesis' drive) through 0.1 m of soil with
// Vs = 200 m/s (travel time 0.5 ms), Q = 30 attenuation, 30 dB receiver SNR, sampled at 1 MHz.
struct BuiltInShot {
  double length_m = 0.1;
  double vs_m_s = 200.0;
  double density_kg_m3 = 1800.0;
  double frequency_hz = 5e3;
};

signal::Trace built_in_trace(const BuiltInShot& b) {
  signal::SyntheticShotOptions o;
  o.pulse.frequency_hz = b.frequency_hz;
  o.path.travel_time_s = b.length_m / b.vs_m_s;
  o.path.quality_factor = 30.0;
  o.snr_db = 30.0;
  o.t0_s = -0.5e-3;
  o.samples = 3000;
  return signal::synthetic_shot(o);
}

int run(const RunArgs& args) {
  std::cerr << stand_in_note << "\n";
  const BuiltInShot b;
  const signal::Trace trace = built_in_trace(b);
  signal::AnalysisSettings s;
  s.travel_length_m = b.length_m;
  s.density_kg_m3 = b.density_kg_m3;
  s.input_frequency_hz = b.frequency_hz;
  s.processing.filter = signal::thesis_lowpass(b.frequency_hz);
  const signal::ShotAnalysis a = signal::analyse_shot(trace, s);
  if (!args.plot.empty())
    write_shot_plot({"built-in synthetic shot", &trace, &a.processed, "input", "output", pick_marks(a)}, args.plot);

  if (args.json) {
    nlohmann::ordered_json doc = shot_json("built-in synthetic shot", a);
    doc["scene"] = {{"kind", "synthetic"},
                    {"note", stand_in_note},
                    {"true_vs_m_s", b.vs_m_s},
                    {"true_g0_pa", b.density_kg_m3 * b.vs_m_s * b.vs_m_s}};
    std::cout << doc.dump(2) << "\n";
    return 0;
  }
  fmt::print("Synthetic bender shot: L = {} m, true Vs = {} m/s, rho = {} kg/m3 (true G0 = {:.4g} MPa)\n",
             b.length_m, b.vs_m_s, b.density_kg_m3, b.density_kg_m3 * b.vs_m_s * b.vs_m_s / 1e6);
  for (const auto& n : a.notes) fmt::print("  {}\n", n);
  for (const auto& m : a.methods)
    fmt::print("  {:<30} t = {:>9.4f} ms  Vs = {:>7.2f} m/s  G0 = {:>7.2f} MPa\n", m.pick.method,
               1e3 * m.travel_time_s, m.vs_m_s, m.g0_pa / 1e6);
  fmt::print("  median Vs {:.2f} m/s, G0 {:.2f} MPa, spread across methods {:.2g} %\n", a.median_vs_m_s,
             a.median_g0_pa / 1e6, a.method_spread_percent);
  fmt::print("  L/lambda {:.3g} at the input frequency, {:.3g} at the received one; receiver SNR {:.3g} dB\n",
             a.l_over_lambda_input, a.l_over_lambda_received, a.receiver_snr_db);
  if (!a.flags.empty()) {
    std::string flags;
    for (const auto& f : a.flags) flags += " " + f;
    fmt::print("  flags:{}\n", flags);
  }
  return 0;
}

} // namespace

Command run_command() {
  return {"run", "Run the default virtual bender-element test (for now: a built-in synthetic shot)",
          [](CLI::App& sub) -> Action {
            auto a = std::make_shared<RunArgs>();
            sub.add_flag("--json", a->json, "Print one JSON object on stdout");
            sub.add_option("--plot", a->plot, "Write a PNG of the shot with every pick marked");
            return [a] { return run(*a); };
          }};
}

} // namespace benderlab::cli
