#include "virtual_test_report.hpp"

#include "analysis_report.hpp"
#include "progress_bar.hpp"
#include "shot_plot.hpp"
#include "xy_plot.hpp"

#include "benderlab/signal/io/trace_csv_writer.hpp"
#include "benderlab/waves/shot_file.hpp"
#include "benderlab/waves/virtual_shot_analysis.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>

namespace benderlab::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

struct Outcome {
  waves::VirtualShot shot;
  std::optional<waves::VirtualShot> half_amplitude; // the linearity check's run, when asked
  waves::VirtualShotAnalysis analysis;
  int runs = 0;       // DEM runs timed: the pulse(s) and the quiet run
  double wall_time_s; // all of them
};

Outcome run_and_analyse(const VirtualTestSpec& spec, const std::string& label, bool linearity_check) {
  StageBars bars;
  const auto started = std::chrono::steady_clock::now();
  const std::vector<double> scales = linearity_check ? std::vector<double>{1.0, 0.5} : std::vector<double>{1.0};
  std::vector<waves::VirtualShot> shots = waves::run_bender_test_at_amplitudes(
      spec.state, spec.system, spec.test, scales, [&](double f) { bars.update(label, f); });
  bars.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const auto settings = waves::virtual_analysis_settings(spec.bulk_density_kg_m3, spec.test.pulse.frequency_hz);
  waves::VirtualShotAnalysis analysis = waves::analyse_virtual_shot(shots.front(), spec.test.receivers, settings);
  Outcome o{std::move(shots.front()), std::nullopt, std::move(analysis),
            static_cast<int>(scales.size()) + (spec.test.subtract_quiet_run ? 1 : 0), wall};
  if (linearity_check) o.half_amplitude = std::move(shots.back());
  return o;
}

const signal::ShotAnalysis& output_analysis(const VirtualTestSpec& spec, const Outcome& o) {
  for (std::size_t r = 0; r < spec.test.receivers.size(); ++r)
    if (spec.test.receivers[r].name == "output") return o.analysis.receivers[r];
  return o.analysis.receivers.back();
}

void write_arrival_plot(const VirtualTestSpec& spec, const Outcome& o, const fs::path& png) {
  std::vector<XySeries> series;
  for (const waves::ArrivalFit& f : o.analysis.fits) {
    XySeries points{f.method, {}, {}, true};
    for (std::size_t k = 0; k < f.distance_m.size(); ++k) {
      points.x.push_back(1e6 * f.distance_m[k]);
      points.y.push_back(1e6 * f.travel_time_s[k]);
    }
    if (!points.x.empty()) series.push_back(std::move(points));
  }
  write_xy_plot({spec.title + ": arrival time against distance", "distance above the transmitter (um)",
                 "travel time (us)", series},
                png);
}

json method_json(const signal::MethodResult* direct, const waves::ArrivalFit& fit, double rho) {
  json j;
  j["direct"] = {{"travel_time_s", finite_or_null(direct ? direct->travel_time_s : nan)},
                 {"vs_m_s", finite_or_null(direct ? direct->vs_m_s : nan)},
                 {"g0_pa", finite_or_null(direct ? direct->g0_pa : nan)}};
  j["arrival_fit"] = {{"vs_m_s", finite_or_null(fit.vs_m_s)},
                      {"g0_pa", finite_or_null(rho * fit.vs_m_s * fit.vs_m_s)},
                      {"offset_s", finite_or_null(fit.offset_s)},
                      {"receivers", fit.distance_m.size()}};
  return j;
}

const signal::MethodResult* find_method(const signal::ShotAnalysis& a, const std::string& name) {
  for (const auto& m : a.methods)
    if (m.pick.method == name) return &m;
  return nullptr;
}

// How far the top receiver is from a linear response: the same test at half the amplitude, its
// output doubled, against the full one (max difference over max |output|). A linear (elastic,
// non-chaotic) specimen gives ~0; contacts that open, slide or rattle, and runs whose tiny
// differences grow, give O(1).
double linearity_error(const waves::VirtualShot& full, const waves::VirtualShot& half) {
  const auto& a = full.trace.channel("output").values;
  const auto& b = half.trace.channel("output").values;
  double peak = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    peak = std::max(peak, std::abs(a[k]));
    worst = std::max(worst, std::abs(a[k] - 2.0 * b[k]));
  }
  return peak > 0.0 ? worst / peak : nan;
}

json optional_json(const std::optional<double>& v) { return v ? finite_or_null(*v) : json(); }

std::optional<double> scaled(const std::optional<double>& factor, double value) {
  if (!factor) return std::nullopt;
  return *factor * value;
}

json measures_json(const VirtualTestSpec& spec) {
  json j = json::object();
  for (const auto& [name, value] : spec.specimen_measures) j[name] = finite_or_null(value);
  return j;
}

double median_of(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return nan;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace

int run_virtual_test(const VirtualTestSpec& given, const VirtualTestOutput& out) {
  VirtualTestSpec spec = given;
  if (spec.retune && spec.vs_estimate_m_s) {
    spec.notes.push_back("no probe run: the pulse is set from the given Vs estimate (--vs-estimate)");
    spec.retune(spec, *spec.vs_estimate_m_s, "the given Vs estimate");
  } else if (spec.retune) {
    // The first arrival is the fastest energy and the least disturbed by the reverberation that
    // follows it in a small specimen; the median of all methods stands in when it is not found.
    const Outcome probe = run_and_analyse(spec, "probe run", false);
    const signal::ShotAnalysis& top = output_analysis(spec, probe);
    const signal::MethodResult* first = find_method(top, "first_deflection");
    const bool found = first && std::isfinite(first->vs_m_s);
    const double vs = found ? first->vs_m_s : top.median_vs_m_s;
    if (!std::isfinite(vs))
      throw std::runtime_error("virtual bender test: the probe run found no arrival at the top receiver");
    spec.retune(spec, vs, found ? "the probe run's first-arrival Vs" : "the probe run's median Vs");
  }
  const Outcome o = run_and_analyse(
      spec, spec.linearity_check ? "virtual bender test (and at half amplitude)" : "virtual bender test",
      spec.linearity_check);
  const signal::ShotAnalysis& top = output_analysis(spec, o);
  const double nonlinearity = o.half_amplitude ? linearity_error(o.shot, *o.half_amplitude) : nan;
  const double rho = spec.bulk_density_kg_m3;
  std::vector<double> fitted;
  for (const auto& f : o.analysis.fits) fitted.push_back(f.vs_m_s);
  const double median_fit_vs = median_of(fitted);
  const double dynamic_g0 = rho * median_fit_vs * median_fit_vs;
  const double f = spec.test.pulse.frequency_hz;

  fs::create_directories(out.directory);
  const fs::path csv = out.directory / "shot.csv", h5 = out.directory / "shot.h5",
                 shot_png = out.directory / "shot.png", arrivals_png = out.directory / "arrivals.png";
  signal::io::write_trace_csv(o.shot.trace, csv);
  waves::write_shot_file(o.shot, h5);
  write_shot_plot({spec.title, &o.shot.trace, &top.processed, "input", "output", pick_marks(top)}, shot_png);
  write_arrival_plot(spec, o, arrivals_png);
  std::vector<std::string> files{csv.string(), h5.string(), shot_png.string(), arrivals_png.string()};
  for (const auto& picture : spec.pictures) files.push_back(picture.string());

  if (out.json) {
    json methods;
    for (const auto& fit : o.analysis.fits) methods[fit.method] = method_json(find_method(top, fit.method), fit, rho);
    json doc{{"scene", spec.title},
             {"travel_length_m", spec.travel_length_m},
             {"bulk_density_kg_m3", rho},
             {"pulse", {{"frequency_hz", f}, {"amplitude_m", spec.test.pulse.amplitude_m},
                        {"cycles", spec.test.pulse.cycles}, {"frequency_over_cutoff", f / spec.cutoff_frequency_hz}}},
             {"peak_shear_strain", o.shot.peak_shear_strain},
             {"linearity_error", finite_or_null(nonlinearity)},
             {"time_step_s", o.shot.time_step_s},
             {"steps_per_run", o.shot.steps},
             {"runs", o.runs},
             {"wall_time_s", o.wall_time_s},
             {"methods", methods},
             {"median_arrival_fit_vs_m_s", finite_or_null(median_fit_vs)},
             {"median_arrival_fit_g0_pa", finite_or_null(dynamic_g0)},
             {"median_direct_vs_m_s", finite_or_null(top.median_vs_m_s)},
             {"static_mean_field_g_pa", spec.static_shear_modulus_pa},
             {"static_probe", spec.static_probe ? json{{"g_pa", spec.static_probe->shear_modulus_pa},
                                                       {"converged", spec.static_probe->converged},
                                                       {"relaxation_steps", spec.static_probe->steps}}
                                                 : json()},
             {"theory_vs_m_s", spec.theory_vs_m_s ? json(*spec.theory_vs_m_s) : json()},
             {"specimen", measures_json(spec)},
             {"effective_density", {{"dem_factor", optional_json(spec.dem_effective_density_factor)},
                                    {"thesis_factor", optional_json(spec.thesis_effective_density_factor)},
                                    {"g0_dem_pa", optional_json(scaled(spec.dem_effective_density_factor, dynamic_g0))},
                                    {"g0_thesis_pa", optional_json(scaled(spec.thesis_effective_density_factor, dynamic_g0))}}},
             {"l_over_lambda", {{"input", finite_or_null(top.l_over_lambda_input)},
                                {"received", finite_or_null(top.l_over_lambda_received)}}},
             {"flags", top.flags},
             {"notes", spec.notes},
             {"files", files}};
    std::cout << doc.dump(2) << "\n";
    return 0;
  }
  fmt::print("{}: virtual bender test over L = {:.4g} um, bulk density {:.5g} kg/m3\n", spec.title,
             1e6 * spec.travel_length_m, rho);
  for (const auto& n : spec.notes) fmt::print("  {}\n", n);
  fmt::print("  pulse {} cycle(s) at {:.4g} MHz ({:.3g} of the cut-off {:.4g} MHz), amplitude {:.3g} m, "
             "peak shear strain {:.2g}\n",
             spec.test.pulse.cycles, f / 1e6, f / spec.cutoff_frequency_hz, spec.cutoff_frequency_hz / 1e6,
             spec.test.pulse.amplitude_m, o.shot.peak_shear_strain);
  if (o.half_amplitude)
    fmt::print("  linearity: half the amplitude, doubled, differs from the full response by {:.2g} of its peak{}\n",
               nonlinearity,
               nonlinearity > 0.1 ? " (NOT linear: the picks below are not a wave speed you can trust)" : "");
  else
    fmt::print("  linearity: not checked (--no-linearity-check)\n");
  fmt::print("  {} steps of {:.4g} s per run, {} DEM runs (pulse{}{}), {:.1f} s wall time\n", o.shot.steps,
             o.shot.time_step_s, o.runs, o.half_amplitude ? ", half-amplitude pulse" : "",
             spec.test.subtract_quiet_run ? ", quiet run" : "", o.wall_time_s);
  fmt::print("  {:<30} {:>22} {:>30}\n", "method", "top receiver: Vs, G0", "arrival-vs-distance fit: Vs, G0");
  for (const auto& fit : o.analysis.fits) {
    const signal::MethodResult* m = find_method(top, fit.method);
    fmt::print("  {:<30} {:>8.2f} m/s {:>7.3g} MPa {:>12.2f} m/s {:>7.3g} MPa ({} receivers)\n", fit.method,
               m ? m->vs_m_s : nan, m ? m->g0_pa / 1e6 : nan, fit.vs_m_s, rho * fit.vs_m_s * fit.vs_m_s / 1e6,
               fit.distance_m.size());
  }
  fmt::print("  median Vs: {:.2f} m/s at the top receiver, {:.2f} m/s from the arrival fits (G0 = {:.4g} MPa)\n",
             top.median_vs_m_s, median_fit_vs, dynamic_g0 / 1e6);
  fmt::print("  static mean-field (Voigt) G = {:.4g} MPa: dynamic G0 / static G = {:.3g}\n",
             spec.static_shear_modulus_pa / 1e6, dynamic_g0 / spec.static_shear_modulus_pa);
  for (const auto& [name, value] : spec.specimen_measures) fmt::print("  {}: {:.5g}\n", name, value);
  if (spec.dem_effective_density_factor)
    fmt::print("  effective density: DEM factor {:.3g} (G0* = {:.4g} MPa){}\n", *spec.dem_effective_density_factor,
               *spec.dem_effective_density_factor * dynamic_g0 / 1e6,
               spec.thesis_effective_density_factor
                   ? fmt::format(", thesis eq. 4.11 factor {:.3g} (G0* = {:.4g} MPa)", *spec.thesis_effective_density_factor,
                                 *spec.thesis_effective_density_factor * dynamic_g0 / 1e6)
                   : std::string());
  if (spec.static_probe)
    fmt::print("  static shear probe G = {:.4g} MPa ({}, {} relaxation steps): dynamic G0 / probe G = {:.3g}\n",
               spec.static_probe->shear_modulus_pa / 1e6, spec.static_probe->converged ? "relaxed" : "NOT relaxed",
               spec.static_probe->steps, dynamic_g0 / spec.static_probe->shear_modulus_pa);
  if (spec.theory_vs_m_s)
    fmt::print("  analytic long-wave Vs = {:.2f} m/s: arrival fits off by {:+.2f} %\n", *spec.theory_vs_m_s,
               100.0 * (median_fit_vs / *spec.theory_vs_m_s - 1.0));
  fmt::print("  L/lambda {:.3g} at the input frequency, {:.3g} at the received one\n", top.l_over_lambda_input,
             top.l_over_lambda_received);
  if (!top.flags.empty()) {
    std::string flags;
    for (const auto& fl : top.flags) flags += " " + fl;
    fmt::print("  flags:{}\n", flags);
  }
  for (const auto& file : files) fmt::print("wrote {}\n", file);
  return 0;
}

} // namespace benderlab::cli
