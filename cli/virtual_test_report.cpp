#include "virtual_test_report.hpp"
#include "json_text.hpp"

#include "analysis_report.hpp"
#include "atomic_file.hpp"
#include "progress_bar.hpp"
#include "shot_plot.hpp"
#include "xy_plot.hpp"

#include "benderlab/signal/io/trace_csv_writer.hpp"
#include "benderlab/waves/shot_file.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace benderlab::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void write_arrival_plot(const VirtualTestSpec& spec, const waves::VirtualTestResult& r, const fs::path& png) {
  std::vector<XySeries> series;
  for (const waves::ArrivalFit& f : r.time_domain.fits) {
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

// Phase speed against frequency: every analysed frequency, those of the long-wave fit, and the
// headline Vs0 with its interval as horizontal lines. Speeds above three times the headline (a
// wavenumber near 0 that a scattered field can give) are left out, so they do not squash the rest.
void write_dispersion_plot(const VirtualTestSpec& spec, const waves::VirtualTestResult& r, const fs::path& png) {
  const waves::DispersionAnalysis& d = *r.dispersion;
  XySeries all{"phase speed, every frequency", {}, {}, true}, fitted{"in the long-wave fit", {}, {}, true};
  double top = 0.0;
  const double highest = std::isfinite(r.headline.vs_m_s) ? 3.0 * r.headline.vs_m_s : std::numeric_limits<double>::infinity();
  for (const waves::DispersionPoint& p : d.points) {
    if (!std::isfinite(p.phase_speed_m_s) || p.phase_speed_m_s > highest) continue;
    (p.in_long_wave_fit ? fitted : all).x.push_back(p.frequency_hz / 1e6);
    (p.in_long_wave_fit ? fitted : all).y.push_back(p.phase_speed_m_s);
    top = std::max(top, p.frequency_hz / 1e6);
  }
  std::vector<XySeries> series{all, fitted};
  const auto line = [&](const std::string& label, double v) {
    if (std::isfinite(v)) series.push_back({label, {0.0, top}, {v, v}, false});
  };
  line("headline Vs", r.headline.vs_m_s);
  line("95 % interval", r.headline.vs_ci95_low_m_s);
  line("95 % interval ", r.headline.vs_ci95_high_m_s);
  write_xy_plot({spec.title + ": dispersion of the receiver field (speeds above 3 x the headline left out)",
                 "frequency (MHz)", "phase speed (m/s)", series},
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


std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

json headline_json(const waves::Headline& h) {
  return {{"vs_m_s", finite_or_null(h.vs_m_s)},
          {"vs_ci95_m_s", {finite_or_null(h.vs_ci95_low_m_s), finite_or_null(h.vs_ci95_high_m_s)}},
          {"g0_pa", finite_or_null(h.g0_pa)},
          {"g0_ci95_pa", {finite_or_null(h.g0_ci95_low_pa), finite_or_null(h.g0_ci95_high_pa)}},
          {"g0_saturated_pa", finite_or_null(h.g0_saturated_pa)},
          {"method", h.method},
          {"flags", h.flags}};
}

json density_json(const waves::SpecimenDensity& d) {
  return {{"convention", "pseudo-2-D slab of thickness 2R: volume = box area x 2R"},
          {"thickness_m", d.thickness_m},
          {"void_ratio", finite_or_null(d.void_ratio)},
          {"dry_kg_m3", d.dry_kg_m3},
          {"solid_kg_m3", finite_or_null(d.solid_kg_m3)},
          {"fluid_kg_m3", d.fluid_kg_m3},
          {"saturated_kg_m3", d.saturated_kg_m3}};
}

json fit_json(const waves::LongWaveFit& f) {
  return {{"vs0_m_s", finite_or_null(f.vs0_m_s)},
          {"vs0_ci95_m_s", {finite_or_null(f.ci95_low_m_s), finite_or_null(f.ci95_high_m_s)}},
          {"points", f.points},
          {"frequency_range_hz", {finite_or_null(f.lowest_frequency_hz), finite_or_null(f.highest_frequency_hz)}}};
}

json dispersion_json(const waves::DispersionAnalysis& d, double slab_spacing_m) {
  json points = json::array();
  for (const auto& p : d.points)
    points.push_back({{"frequency_hz", p.frequency_hz},
                      {"wavenumber_rad_m", p.wavenumber_rad_m},
                      {"attenuation_np_m", p.attenuation_np_m},
                      {"phase_speed_m_s", finite_or_null(p.phase_speed_m_s)},
                      {"misfit", p.misfit},
                      {"relative_power", p.relative_power},
                      {"in_long_wave_fit", p.in_long_wave_fit}});
  json blocks = json::array();
  for (const auto& b : d.blocks) blocks.push_back(fit_json(b));
  return {{"slab_spacing_m", slab_spacing_m},
          {"window_decay_rate_1_s", d.window_decay_rate_1_s},
          {"long_wave", fit_json(d.long_wave)},
          {"sub_columns", blocks},
          {"band_edge_hz", finite_or_null(d.band_edge_hz)},
          {"peak_frequency_hz", finite_or_null(d.peak_frequency_hz)},
          {"points", points}};
}

std::string dispersion_text(const waves::DispersionAnalysis& d, double slab_spacing_m) {
  std::string text;
  text += fmt::format("  dispersion of the receiver field (slabs {:.3g} um apart, weight exp(-{:.3g}/us t)):\n",
             1e6 * slab_spacing_m, d.window_decay_rate_1_s / 1e6);
  text += fmt::format("    {:>9} {:>14} {:>11} {:>12} {:>7}\n", "f (MHz)", "wavelength (um)", "c (m/s)", "alpha (1/mm)", "misfit");
  for (const auto& p : d.points)
    text += fmt::format("    {:>9.4f} {:>14.4g} {:>11.4g} {:>12.3g} {:>7.2f}{}\n", p.frequency_hz / 1e6,
               1e6 * 2.0 * std::numbers::pi / p.wavenumber_rad_m, p.phase_speed_m_s, p.attenuation_np_m / 1e3, p.misfit,
               p.in_long_wave_fit ? "  *" : "");
  text += fmt::format("    (* in the long-wave fit) Vs0 {:.4g} m/s (95 % {:.4g}-{:.4g}) over {} frequencies\n", d.long_wave.vs0_m_s,
             d.long_wave.ci95_low_m_s, d.long_wave.ci95_high_m_s, d.long_wave.points);
  std::string blocks;
  for (const auto& b : d.blocks) blocks += fmt::format(" {:.4g}", b.vs0_m_s);
  if (!blocks.empty()) text += fmt::format("    sub-columns, bottom to top: Vs0 (m/s){}\n", blocks);
  text += fmt::format("    band edge (transmission to the top quarter < 1 %): {:.4g} MHz; spectral peak {:.4g} MHz\n",
             d.band_edge_hz / 1e6, d.peak_frequency_hz / 1e6);
  return text;
}

} // namespace

json report_virtual_test(const VirtualTestSpec& spec, const waves::VirtualTestResult& r, const VirtualTestOutput& out) {
  const signal::ShotAnalysis& top = waves::top_receiver(r.time_domain, r.test.receivers);
  const waves::Headline& h = r.headline;
  const waves::SpecimenDensity& density = spec.plan.density;
  const double rho = density.dry_kg_m3;
  const std::optional<waves::ElasticProbeResult>& probe = spec.plan.static_probe;
  const double median_fit_vs = waves::median_arrival_fit_vs_m_s(r.time_domain);
  const double f = r.test.pulse.frequency_hz;
  const auto offset_percent = [&](double vs) { return 100.0 * (vs / h.vs_m_s - 1.0); };
  std::vector<std::string> notes = spec.notes;
  notes.insert(notes.end(), r.notes.begin(), r.notes.end());

  fs::create_directories(out.directory);
  const fs::path csv = out.directory / "shot.csv", h5 = out.directory / "shot.h5",
                 shot_png = out.directory / "shot.png", arrivals_png = out.directory / "arrivals.png",
                 dispersion_png = out.directory / "dispersion.png";
  // The scope-like table holds what the pickers saw, so `benderlab analyse` gives their numbers.
  signal::io::write_trace_csv(
      spec.plan.picker_record_s > 0.0 ? waves::record_until(r.shot, spec.plan.picker_record_s).trace : r.shot.trace, csv);
  waves::write_shot_file(r.shot, h5);
  write_shot_plot({spec.title, &r.shot.trace, &top.processed, "input", "output", pick_marks(top)}, shot_png);
  write_arrival_plot(spec, r, arrivals_png);
  std::vector<std::string> files{csv.string(), h5.string(), shot_png.string(), arrivals_png.string()};
  if (r.dispersion) {
    write_dispersion_plot(spec, r, dispersion_png);
    files.push_back(dispersion_png.string());
  }
  for (const auto& picture : spec.pictures) files.push_back(picture.string());

  json doc;
  {
    json methods;
    for (const auto& fit : r.time_domain.fits) {
      methods[fit.method] = method_json(waves::find_method(top, fit.method), fit, rho);
      methods[fit.method]["arrival_fit"]["offset_from_headline_percent"] = finite_or_null(offset_percent(fit.vs_m_s));
    }
    doc = json{{"scene", spec.title},
             {"headline", headline_json(h)},
             {"travel_length_m", spec.plan.travel_length_m},
             {"bulk_density_kg_m3", rho},
             {"density", density_json(density)},
             {"pulse", {{"frequency_hz", f}, {"amplitude_m", r.test.pulse.amplitude_m},
                        {"cycles", r.test.pulse.cycles}, {"frequency_over_cutoff", f / spec.plan.cutoff_frequency_hz}}},
             {"peak_shear_strain", r.shot.peak_shear_strain},
             {"linearity_error", finite_or_null(r.linearity_error)},
             {"time_step_s", r.shot.time_step_s},
             {"steps_per_run", r.shot.steps},
             {"wave", r.test.axis == waves::DriveAxis::x ? "shear" : "compression"},
             {"runs", r.runs},
             {"dynamics", r.test.dynamics == waves::Dynamics::frozen_network ? "frozen_network" : "dem"},
             {"wall_time_s", r.wall_time_s},
             {"dispersion", r.dispersion ? dispersion_json(*r.dispersion, spec.plan.slab_spacing_m) : json()},
             {"methods", methods},
             {"median_arrival_fit_vs_m_s", finite_or_null(median_fit_vs)},
             {"median_direct_vs_m_s", finite_or_null(top.median_vs_m_s)},
             {"static_mean_field_g_pa", spec.static_shear_modulus_pa},
             {"static_probe", probe ? json{{"g_pa", finite_or_null(probe->shear_modulus_pa)},
                                           {"vs_m_s", finite_or_null(std::sqrt(probe->shear_modulus_pa / rho))},
                                           {"solved", probe->solved},
                                           {"relative_residual", probe->relative_residual},
                                           {"method", "frozen contact network, linear solve"}}
                                     : json()},
             {"theory_vs_m_s", spec.theory_vs_m_s ? json(*spec.theory_vs_m_s) : json()},
             {"specimen", measures_json(spec)},
             {"effective_density", {{"dem_factor", optional_json(spec.dem_effective_density_factor)},
                                    {"thesis_factor", optional_json(spec.thesis_effective_density_factor)},
                                    {"g0_dem_pa", optional_json(scaled(spec.dem_effective_density_factor, h.g0_pa))},
                                    {"g0_thesis_pa", optional_json(scaled(spec.thesis_effective_density_factor, h.g0_pa))}}},
             {"l_over_lambda", {{"input", finite_or_null(top.l_over_lambda_input)},
                                {"received", finite_or_null(top.l_over_lambda_received)}}},
             {"flags", top.flags},
             {"notes", notes},
             {"files", files}};
  }
  if (out.json && !out.quiet) {
    std::cout << json_text(doc) << "\n";
    return doc;
  }
  std::string text;
  text += fmt::format("{}: virtual bender test over L = {:.4g} um\n", spec.title, 1e6 * spec.plan.travel_length_m);
  // A compression wave's rho V^2 is the constrained modulus M, not G0.
  const bool shear = r.test.axis == waves::DriveAxis::x;
  text += fmt::format("  {} = {:.4g} m/s (95 % {:.4g}-{:.4g}), {} = {:.4g} MPa (95 % {:.4g}-{:.4g}) with the dry density "
             "{:.5g} kg/m3",
             shear ? "Vs" : "Vp", h.vs_m_s, h.vs_ci95_low_m_s, h.vs_ci95_high_m_s, shear ? "G0" : "M", h.g0_pa / 1e6,
             h.g0_ci95_low_pa / 1e6, h.g0_ci95_high_pa / 1e6, rho);
  if (density.fluid_kg_m3 > 0.0)
    text += fmt::format("; {:.4g} MPa with the pore fluid's mass (saturated {:.5g} kg/m3)", h.g0_saturated_pa / 1e6,
               density.saturated_kg_m3);
  text += fmt::format("\n    from {}\n", h.method);
  text += fmt::format("    headline flags: {}\n", h.flags.empty() ? std::string("none") : join(h.flags));
  for (const auto& n : notes) text += fmt::format("  {}\n", n);
  text += fmt::format("  pulse {} cycle(s) at {:.4g} MHz ({:.3g} of the cut-off {:.4g} MHz), amplitude {:.3g} m, "
             "peak shear strain {:.2g}\n",
             r.test.pulse.cycles, f / 1e6, f / spec.plan.cutoff_frequency_hz, spec.plan.cutoff_frequency_hz / 1e6,
             r.test.pulse.amplitude_m, r.shot.peak_shear_strain);
  if (r.half_amplitude)
    text += fmt::format("  linearity: half the amplitude, doubled, differs from the full response by {:.2g} of its peak{}\n",
               r.linearity_error,
               r.linearity_error > 0.1 ? " (NOT linear: the speeds below are not a wave speed you can trust)" : "");
  else
    text += fmt::format("  linearity: not checked (--no-linearity-check)\n");
  const bool frozen = r.test.dynamics == waves::Dynamics::frozen_network;
  text += fmt::format("  {} steps of {:.4g} s per run, {} {} runs (pulse{}{}), {:.1f} s wall time\n", r.shot.steps,
             r.shot.time_step_s, r.runs, frozen ? "frozen-network" : "DEM", r.half_amplitude ? ", half-amplitude pulse" : "",
             r.test.subtract_quiet_run && !frozen ? ", quiet run" : "", r.wall_time_s);
  if (r.dispersion) text += dispersion_text(*r.dispersion, spec.plan.slab_spacing_m);
  text += fmt::format("  time-domain methods {:<19} {:>22} {:>32}\n", "", "top receiver: Vs, G0", "arrival-vs-distance fit: Vs, G0");
  for (const auto& fit : r.time_domain.fits) {
    const signal::MethodResult* m = waves::find_method(top, fit.method);
    text += fmt::format("    {:<36} {:>8.2f} m/s {:>7.3g} MPa {:>10.2f} m/s {:>7.3g} MPa {:>+8.0f} % ({} receivers)\n", fit.method,
               m ? m->vs_m_s : nan, m ? m->g0_pa / 1e6 : nan, fit.vs_m_s, rho * fit.vs_m_s * fit.vs_m_s / 1e6,
               offset_percent(fit.vs_m_s), fit.distance_m.size());
  }
  text += fmt::format("    (the last column: the arrival fit's offset from the headline Vs)\n");
  text += fmt::format("  static mean-field (Voigt) G = {:.4g} MPa: headline G0 / Voigt G = {:.3g}\n",
             spec.static_shear_modulus_pa / 1e6, h.g0_pa / spec.static_shear_modulus_pa);
  text += fmt::format("  contacts at their friction cap (sliding): {} of {}\n", spec.plan.capped_contacts, spec.plan.contacts);
  if (spec.plan.static_probe_sliding)
    text += fmt::format("  static shear probe with the capped contacts sliding: G = {:.4g} MPa, sqrt(G / rho) = {:.4g} m/s\n",
               spec.plan.static_probe_sliding->shear_modulus_pa / 1e6,
               std::sqrt(spec.plan.static_probe_sliding->shear_modulus_pa / rho));
  if (probe)
    text += fmt::format("  static shear probe (frozen network) G = {:.4g} MPa, sqrt(G / rho) = {:.4g} m/s{}: headline G0 / probe G "
               "= {:.3g}\n",
               probe->shear_modulus_pa / 1e6, std::sqrt(probe->shear_modulus_pa / rho),
               probe->solved ? "" : " (NOT solved: " + probe->note + ")", h.g0_pa / probe->shear_modulus_pa);
  if (spec.theory_vs_m_s)
    text += fmt::format("  analytic long-wave Vs = {:.2f} m/s: headline off by {:+.3f} %\n", *spec.theory_vs_m_s,
               100.0 * (h.vs_m_s / *spec.theory_vs_m_s - 1.0));
  text += fmt::format("  density: dry {:.5g}, solid {:.5g}, saturated {:.5g} kg/m3 (fluid {:.5g}), void ratio {:.4g}, slab "
             "{:.3g} um\n",
             density.dry_kg_m3, density.solid_kg_m3, density.saturated_kg_m3, density.fluid_kg_m3, density.void_ratio,
             1e6 * density.thickness_m);
  for (const auto& [name, value] : spec.specimen_measures) text += fmt::format("  {}: {:.5g}\n", name, value);
  if (spec.dem_effective_density_factor)
    text += fmt::format("  effective density: DEM factor {:.3g} (G0* = {:.4g} MPa){}\n", *spec.dem_effective_density_factor,
               *spec.dem_effective_density_factor * h.g0_pa / 1e6,
               spec.thesis_effective_density_factor
                   ? fmt::format(", thesis eq. 4.11 factor {:.3g} (G0* = {:.4g} MPa)", *spec.thesis_effective_density_factor,
                                 *spec.thesis_effective_density_factor * h.g0_pa / 1e6)
                   : std::string());
  text += fmt::format("  L/lambda {:.3g} at the input frequency, {:.3g} at the received one\n", top.l_over_lambda_input,
             top.l_over_lambda_received);
  if (!top.flags.empty()) text += fmt::format("  top receiver's signal flags: {}\n", join(top.flags));
  for (const auto& file : files) text += fmt::format("wrote {}\n", file);
  if (out.quiet) write_file_atomically(out.directory / "report.txt", text);
  else std::cout << text;
  return doc;
}

int run_virtual_test(const VirtualTestSpec& spec, const VirtualTestOutput& out) {
  StageBars bars;
  const waves::VirtualTestResult r = waves::run_virtual_test(
      spec.plan, spec.options, [&](const std::string& stage, double f) { bars.update(stage, f); });
  bars.finish();
  report_virtual_test(spec, r, out);
  return 0;
}

} // namespace benderlab::cli
