#include "benderlab/waves/virtual_test.hpp"

#include "benderlab/dem/specimen.hpp"

#include <fmt/core.h>
#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace benderlab::waves {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

struct Runs {
  std::vector<VirtualShot> shots; // full amplitude, then half when asked
  VirtualShotAnalysis analysis;
  int runs = 0;
  double wall_time_s = 0.0;
};

Runs run_and_analyse(const VirtualTestPlan& plan, const BenderTestSettings& test, bool half_too,
                     const std::string& stage, const TestProgress& progress) {
  const auto started = std::chrono::steady_clock::now();
  const std::vector<double> scales = half_too ? std::vector<double>{1.0, 0.5} : std::vector<double>{1.0};
  Runs r;
  r.shots = run_bender_test_at_amplitudes(plan.state, plan.system, test, scales, [&](double f) {
    if (progress) progress(stage, f);
  });
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  r.runs = static_cast<int>(scales.size()) + (test.subtract_quiet_run && test.dynamics == Dynamics::dem ? 1 : 0);
  const auto settings = virtual_analysis_settings(plan.density.dry_kg_m3, test.pulse.frequency_hz);
  r.analysis = analyse_virtual_shot(plan.picker_record_s > 0.0 ? record_until(r.shots.front(), plan.picker_record_s)
                                                               : r.shots.front(),
                                    test.receivers, settings);
  return r;
}

Headline headline_of(const VirtualTestPlan& plan, const VirtualTestResult& r, std::vector<std::string>& notes) {
  Headline h;
  if (r.dispersion && r.dispersion->long_wave.found) {
    const DispersionAnalysis& d = *r.dispersion;
    const LongWaveFit& fit = d.long_wave;
    h.found = true;
    h.vs_m_s = fit.vs0_m_s;
    h.vs_ci95_low_m_s = fit.ci95_low_m_s;
    h.vs_ci95_high_m_s = fit.ci95_high_m_s;
    h.method = fmt::format("{}, the long-wave limit of the dispersion of the receiver field (two plane waves per "
                           "frequency; k^2 = a1 w^2{} over {} frequencies, {:.3g}-{:.3g} MHz)",
                           r.test.axis == DriveAxis::x ? "Vs0" : "Vp0 (a compression wave)",
                           fit.dispersive ? " + a2 w^4" : "", fit.points, fit.lowest_frequency_hz / 1e6,
                           fit.highest_frequency_hz / 1e6);
    notes.push_back("interval: the long-wave fit's 95 % (the scatter of its frequencies about the fit)");
    double misfit = 0.0;
    for (const DispersionPoint& p : d.points)
      if (p.in_long_wave_fit) misfit += p.misfit / static_cast<double>(fit.points);
    if (fit.points < 5) h.flags.push_back(flag_few_points);
    if (misfit > 0.3) h.flags.push_back(flag_scattering);
    if (!std::isfinite(fit.ci95_high_m_s)) h.flags.push_back(flag_unbounded);
    if (r.test.axis == DriveAxis::x && plan.static_probe && plan.static_probe->solved) {
      const double static_vs = std::sqrt(plan.static_probe->shear_modulus_pa / plan.density.dry_kg_m3);
      if (std::abs(fit.vs0_m_s / static_vs - 1.0) > 0.2) h.flags.push_back(flag_static_disagrees);
    }
  } else {
    h.vs_m_s = median_arrival_fit_vs_m_s(r.time_domain);
    h.found = std::isfinite(h.vs_m_s);
    for (const ArrivalFit& f : r.time_domain.fits) {
      if (!std::isfinite(f.vs_m_s)) continue;
      h.vs_ci95_low_m_s = std::isfinite(h.vs_ci95_low_m_s) ? std::min(h.vs_ci95_low_m_s, f.vs_m_s) : f.vs_m_s;
      h.vs_ci95_high_m_s = std::isfinite(h.vs_ci95_high_m_s) ? std::max(h.vs_ci95_high_m_s, f.vs_m_s) : f.vs_m_s;
    }
    h.method = "median of the time-domain arrival fits (no long-wave dispersion fit: the range is the methods' "
               "smallest to largest, not a confidence interval)";
    h.flags.push_back(flag_no_dispersion);
  }
  if (std::isfinite(r.linearity_error) && r.linearity_error > 0.1) h.flags.push_back(flag_nonlinear);
  double response = 0.0;
  for (const Receiver& receiver : r.test.receivers)
    for (double u : r.shot.trace.channel(receiver.name).values) response = std::max(response, std::abs(u));
  if (response > 20.0 * r.test.pulse.amplitude_m) h.flags.push_back(flag_event);
  const double rho = plan.density.dry_kg_m3;
  h.g0_pa = rho * h.vs_m_s * h.vs_m_s;
  h.g0_ci95_low_pa = rho * h.vs_ci95_low_m_s * h.vs_ci95_low_m_s;
  h.g0_ci95_high_pa = rho * h.vs_ci95_high_m_s * h.vs_ci95_high_m_s;
  h.g0_saturated_pa = plan.density.saturated_kg_m3 * h.vs_m_s * h.vs_m_s;
  return h;
}

} // namespace

Headline replicate_headline(const std::vector<Headline>& replicates) {
  if (replicates.size() < 2) throw std::invalid_argument("replicate headline: needs at least two replicates");
  const double n = static_cast<double>(replicates.size());
  const double t = gsl_cdf_tdist_Pinv(0.975, n - 1.0);
  const auto mean_and_half_width = [&](auto value) {
    double sum = 0.0, squares = 0.0;
    for (const Headline& h : replicates) sum += value(h);
    const double mean = sum / n;
    for (const Headline& h : replicates) squares += (value(h) - mean) * (value(h) - mean);
    return std::pair{mean, t * std::sqrt(squares / (n - 1.0) / n)};
  };
  for (const Headline& h : replicates)
    if (!h.found) throw std::invalid_argument("replicate headline: a replicate has no headline");
  Headline out;
  out.found = true;
  const auto [vs, vs_half] = mean_and_half_width([](const Headline& h) { return h.vs_m_s; });
  const auto [g0, g0_half] = mean_and_half_width([](const Headline& h) { return h.g0_pa; });
  out.vs_m_s = vs;
  out.vs_ci95_low_m_s = vs - vs_half;
  out.vs_ci95_high_m_s = vs + vs_half;
  out.g0_pa = g0;
  out.g0_ci95_low_pa = g0 - g0_half;
  out.g0_ci95_high_pa = g0 + g0_half;
  out.g0_saturated_pa = mean_and_half_width([](const Headline& h) { return h.g0_saturated_pa; }).first;
  out.method = fmt::format("mean of {} independently prepared replicates, each by its own headline ({}); the "
                           "interval: the mean's Student-t 95 % over the replicates",
                           replicates.size(), replicates.front().method.substr(0, replicates.front().method.find(',')));
  for (const Headline& h : replicates)
    for (const std::string& f : h.flags)
      if (std::find(out.flags.begin(), out.flags.end(), f) == out.flags.end()) out.flags.push_back(f);
  return out;
}

VirtualShot record_until(const VirtualShot& shot, double time_s) {
  const std::size_t keep = std::min(shot.trace.size(), shot.trace.samples_before(time_s) + 1);
  std::vector<signal::Channel> channels = shot.trace.channels();
  for (signal::Channel& c : channels) c.values.resize(keep);
  VirtualShot cut = shot;
  cut.trace = shot.trace.with_channels(std::move(channels));
  return cut;
}

double linearity_error(const VirtualShot& full, const VirtualShot& half) {
  const auto& a = full.trace.channel("output").values;
  const auto& b = half.trace.channel("output").values;
  double peak = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    peak = std::max(peak, std::abs(a[k]));
    worst = std::max(worst, std::abs(a[k] - 2.0 * b[k]));
  }
  return peak > 0.0 ? worst / peak : nan;
}

PlaneWaveField plane_wave_field(const VirtualShot& shot, const std::vector<Receiver>& receivers, double slab_spacing_m) {
  PlaneWaveField field;
  field.slab_spacing_m = slab_spacing_m;
  field.sample_interval_s = shot.trace.dt();
  for (const Receiver& r : receivers) field.displacement_m.push_back(shot.trace.channel(r.name).values);
  field.source_displacement_m = shot.trace.channel("input").values;
  return field;
}

VirtualTestResult run_virtual_test(const VirtualTestPlan& plan, const VirtualTestOptions& options,
                                   const TestProgress& progress) {
  BenderTestSettings test = plan.test;
  std::vector<std::string> notes;
  const auto retune = [&](double vs, const std::string& source) {
    notes.push_back(fmt::format("pulse set from {} {:.4g} m/s{}", source, vs, plan.retune(test, vs)));
  };
  const bool static_speed = plan.static_probe && plan.static_probe->solved && plan.static_probe->shear_modulus_pa > 0.0;
  if (plan.retune && options.vs_estimate_m_s) {
    notes.push_back("no probe run: the pulse is set from the given Vs estimate");
    retune(*options.vs_estimate_m_s, "the given Vs estimate");
  } else if (plan.retune && static_speed) {
    retune(std::sqrt(plan.static_probe->shear_modulus_pa / plan.density.dry_kg_m3), "the static probe's sqrt(G / rho)");
  } else if (plan.retune) {
    // The first arrival is the fastest energy and the least disturbed by the reverberation that
    // follows it; the median of all methods stands in when it is not found.
    const Runs probe = run_and_analyse(plan, test, false, "probe run", progress);
    const signal::ShotAnalysis& top = top_receiver(probe.analysis, test.receivers);
    const signal::MethodResult* first = find_method(top, "first_deflection");
    const bool found = first && std::isfinite(first->vs_m_s);
    const double vs = found ? first->vs_m_s : top.median_vs_m_s;
    if (!std::isfinite(vs)) throw std::runtime_error("virtual bender test: the probe run found no arrival at the top receiver");
    notes.push_back(fmt::format("probe run: {} steps in {:.1f} s", probe.shots.front().steps, probe.wall_time_s));
    retune(vs, found ? "the probe run's first-arrival Vs" : "the probe run's median Vs");
  }
  Runs reported = run_and_analyse(plan, test, options.linearity_check, "virtual bender test", progress);
  std::optional<VirtualShot> half;
  if (options.linearity_check) half = std::move(reported.shots.back());
  VirtualTestResult r{.test = std::move(test),
                      .shot = std::move(reported.shots.front()),
                      .half_amplitude = std::move(half),
                      .time_domain = std::move(reported.analysis),
                      .dispersion = std::nullopt,
                      .linearity_error = nan,
                      .headline = {},
                      .notes = std::move(notes),
                      .runs = reported.runs,
                      .wall_time_s = reported.wall_time_s};
  if (r.half_amplitude) r.linearity_error = linearity_error(r.shot, *r.half_amplitude);
  if (plan.slab_spacing_m > 0.0 && r.test.receivers.size() >= 3)
    r.dispersion = analyse_dispersion(plane_wave_field(r.shot, r.test.receivers, plan.slab_spacing_m), options.dispersion);
  r.headline = headline_of(plan, r, r.notes);
  return r;
}

VirtualTestPlan specimen_test_plan(const dem::System<2>& specimen, const dem::SystemSettings& system,
                                   const SpecimenBenderSettings& settings, double fluid_density_kg_m3,
                                   bool static_probe) {
  const SpecimenBenderPlan p = plan_specimen_bender_test(specimen, settings);
  VirtualTestPlan plan;
  plan.state = p.state;
  plan.system = system;
  plan.test = p.test;
  plan.travel_length_m = p.travel_length_m;
  plan.slab_spacing_m = settings.slab_thickness_m > 0.0 ? p.slab_spacing_m : 0.0;
  plan.cutoff_frequency_hz = p.cutoff_frequency_hz;
  plan.density = specimen_density(specimen, fluid_density_kg_m3);
  if (static_probe && !dem::has_side_walls(specimen)) {
    const auto top = rods_near_wall(specimen, dem::BoxWall::top, settings.transmitter_gap_m);
    for (bool sliding : {false, true}) {
      (sliding ? plan.static_probe_sliding : plan.static_probe) =
          elastic_shear_probe(specimen, p.test.transmitter, top, dem::box_width_m(specimen), p.thickness_m, sliding);
    }
  }
  const ElasticNetwork network = elastic_network(specimen);
  plan.capped_contacts = network.capped_tangential;
  plan.contacts = network.contacts;
  plan.retune = [p, settings](BenderTestSettings& test, double vs) {
    SpecimenBenderPlan tuned = p;
    const bool capped = tune_pulse(tuned, vs, settings.travel_times, settings.max_cutoff_fraction, settings);
    test = tuned.test;
    return fmt::format(" for L/lambda = {:.3g}{}", settings.l_over_lambda,
                       capped ? fmt::format(", capped at {:.2g} of the cut-off", settings.max_cutoff_fraction)
                              : std::string());
  };
  return plan;
}

VirtualTestPlan lattice_test_plan(const LatticeBenderPlan& lattice, const dem::SystemSettings& system) {
  VirtualTestPlan plan;
  plan.state = lattice.lattice.state;
  plan.system = system;
  plan.test = lattice.test;
  plan.travel_length_m = lattice.travel_length_m;
  plan.slab_spacing_m = lattice.slab_spacing_m;
  plan.cutoff_frequency_hz = lattice.cutoff_frequency_hz;
  plan.test.duration_s = 8.0 * lattice.test.duration_s;
  plan.picker_record_s = lattice.test.duration_s;
  plan.density.thickness_m = 2.0 * lattice.lattice.state.particles.largest_radius();
  plan.density.dry_kg_m3 = plan.density.solid_kg_m3 = plan.density.saturated_kg_m3 = lattice.density_kg_m3;
  const dem::System<2> system_of(lattice.lattice.state, system);
  plan.static_probe = elastic_shear_probe(system_of, lattice.lattice.rows.front(), lattice.lattice.rows.back(),
                                          system_of.box().length_m().x(), plan.density.thickness_m);
  return plan;
}

} // namespace benderlab::waves
