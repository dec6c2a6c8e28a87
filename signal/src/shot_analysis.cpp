#include "benderlab/signal/shot_analysis.hpp"

#include "benderlab/signal/shot_spectra.hpp"
#include "benderlab/signal/spectrum.hpp"
#include "benderlab/signal/stiffness.hpp"
#include "peak_search.hpp"
#include "pick_support.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace benderlab::signal {
namespace {

bool wanted(const AnalysisSettings& s, const std::string& method) {
  return s.methods.empty() || std::find(s.methods.begin(), s.methods.end(), method) != s.methods.end();
}

void validate(const Trace& trace, const AnalysisSettings& s) {
  if (!(s.travel_length_m > 0.0) || !std::isfinite(s.travel_length_m))
    throw std::invalid_argument("analysis: travel length must be > 0 m, got " + detail::brief_number(s.travel_length_m));
  if (!(s.density_kg_m3 > 0.0) || !std::isfinite(s.density_kg_m3))
    throw std::invalid_argument("analysis: density must be > 0 kg/m3, got " + detail::brief_number(s.density_kg_m3));
  if (s.input_frequency_hz && !(*s.input_frequency_hz > 0.0 && std::isfinite(*s.input_frequency_hz)))
    throw std::invalid_argument("analysis: input frequency must be > 0 Hz, got " + detail::brief_number(*s.input_frequency_hz));
  if (!std::isfinite(s.system_delay_s) || s.system_delay_s < 0.0)
    throw std::invalid_argument("analysis: system delay must be finite and >= 0 s, got " +
                                detail::brief_number(s.system_delay_s));
  const auto& known = travel_time_methods();
  for (const auto& m : s.methods)
    if (std::find(known.begin(), known.end(), m) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw std::invalid_argument("analysis: unknown method '" + m + "' (known: " + list + ")");
    }
  if (s.input_channel == s.output_channel)
    throw std::invalid_argument("analysis: input and output are the same channel '" + s.input_channel + "'");
  for (const std::string& name : {s.input_channel, s.output_channel}) {
    const auto& values = trace.channel(name).values; // throws naming the missing channel and those present
    const auto beyond = std::find_if(values.begin(), values.end(),
                                     [](double v) { return !(std::abs(v) <= largest_analysable_sample); });
    if (beyond != values.end()) {
      const auto i = static_cast<std::size_t>(beyond - values.begin());
      throw std::invalid_argument("analysis: channel '" + name + "' holds " + detail::brief_number(*beyond) +
                                  " at sample " + std::to_string(i) + " (t = " + detail::brief_number(trace.time(i)) +
                                  " s); samples beyond " + detail::brief_number(largest_analysable_sample) +
                                  " in magnitude would overflow the correlations and spectra (an overflow marker or a "
                                  "wrong column?)");
    }
  }
}

// Root mean square of v - offset.
double rms_about(std::span<const double> v, double offset) {
  double sum = 0.0;
  for (double x : v) sum += (x - offset) * (x - offset);
  return v.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(v.size()));
}

double mean(std::span<const double> v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

// 20 log10(signal RMS / noise RMS) of the base-line-corrected, unfiltered output. Noise: the
// pre-trigger samples. Signal: two periods of the received frequency centred on the largest
// |output| after the trigger, so that the figure does not depend on how long the record runs on.
double receiver_snr_db(const Trace& corrected, const std::string& output, double received_hz) {
  const auto& v = corrected.channel(output).values;
  const std::size_t split = pretrigger_sample_count(corrected);
  if (split < 2 || split >= v.size() || !std::isfinite(received_hz) || !(received_hz > 0.0))
    return std::numeric_limits<double>::quiet_NaN();
  const std::span<const double> all(v);
  const auto before = all.first(split), after = all.subspan(split);
  // Measured about the pre-trigger mean even when the base line is left alone: an offset is not noise.
  const double offset = mean(before);
  const std::size_t peak =
      detail::first_largest({0, after.size()}, [after, offset](std::size_t i) { return std::abs(after[i] - offset); });
  const auto half = static_cast<std::size_t>(std::ceil(1.0 / (received_hz * corrected.dt())));
  const std::size_t from = peak > half ? peak - half : 0, to = std::min(after.size(), peak + half + 1);
  const double noise = rms_about(before, offset), wave = rms_about(after.subspan(from, to - from), offset);
  if (noise == 0.0) return std::numeric_limits<double>::infinity();
  return 20.0 * std::log10(wave / noise);
}

std::vector<Pick> run_pickers(const ShotView& view, const ShotSpectra& spectra, const AnalysisSettings& s) {
  std::vector<Pick> picks;
  if (wanted(s, "first_main_peak")) picks.push_back(first_main_peak(view, s.window, s.first_main_peak));
  if (wanted(s, "first_deflection") || wanted(s, "first_bump") || wanted(s, "first_zero_crossing")) {
    auto cp = characteristic_points(view, s.window, s.characteristic_points);
    for (Pick* p : {&cp.first_deflection, &cp.first_bump, &cp.first_zero_crossing})
      if (wanted(s, p->method)) picks.push_back(std::move(*p));
  }
  if (wanted(s, "cross_correlation_first_major") || wanted(s, "cross_correlation_global")) {
    auto cc = cross_correlation_picks(spectra, s.window, s.cross_correlation);
    for (Pick* p : {&cc.first_major, &cc.global})
      if (wanted(s, p->method)) picks.push_back(std::move(*p));
  }
  if (wanted(s, "cross_spectrum_phase"))
    picks.push_back(cross_spectrum_pick(spectra, s.window, s.cross_spectrum).pick);
  return picks;
}

// Methods that see the output inverted against those that see it in phase: one of them has
// picked the wrong lobe, or the receiver is wired the other way round (--polarity).
void flag_polarity_disagreement(const std::vector<MethodResult>& methods, std::vector<std::string>& flags) {
  bool positive = false, negative = false;
  for (const auto& m : methods)
    if (m.pick.found) positive |= m.pick.polarity > 0, negative |= m.pick.polarity < 0;
  if (positive && negative) flags.push_back("polarity_disagrees");
}

void flag_near_field(const char* which, double ratio, std::vector<std::string>& flags) {
  if (!std::isfinite(ratio)) return;
  if (ratio < near_field_unusable_ratio)
    flags.push_back(std::string("near_field_") + which + "_below_2");
  else if (ratio < near_field_reliable_ratio)
    flags.push_back(std::string("near_field_") + which + "_below_3.33");
}

// Methods that disagree by more than this (max - min over the median) deserve a look.
constexpr double method_spread_warning_percent = 10.0;

} // namespace

const std::vector<std::string>& travel_time_methods() {
  static const std::vector<std::string> names = {
      "first_main_peak",          "first_deflection",       "first_bump",
      "first_zero_crossing",      "cross_correlation_first_major", "cross_correlation_global",
      "cross_spectrum_phase"};
  return names;
}

ButterworthSpec thesis_lowpass(double input_frequency_hz) {
  return ButterworthSpec::lowpass(1, 5.0 * input_frequency_hz);
}

ShotAnalysis analyse_shot(const Trace& trace, const AnalysisSettings& s) {
  validate(trace, s);
  // Selecting copies both channels: not needed when the trace holds just them, in this order.
  const auto& channels = trace.channels();
  const bool just_the_pair =
      channels.size() == 2 && channels[0].name == s.input_channel && channels[1].name == s.output_channel;
  const std::optional<Trace> selected =
      just_the_pair ? std::nullopt : std::optional(trace.select({s.input_channel, s.output_channel}));
  // Base line first, on its own: the receiver's signal-to-noise ratio is measured before any filter.
  const ProcessingSettings baseline_only{s.processing.baseline, std::nullopt, false};
  ProcessedTrace corrected = process_trace(selected ? *selected : trace, baseline_only,
                                           std::numeric_limits<double>::quiet_NaN());
  // A causal filter's delay is reported at the drive frequency; only then is it needed this early.
  const bool delay_wanted = s.processing.filter && s.processing.causal_filter;
  const double delay_hz = s.input_frequency_hz.value_or(
      delay_wanted ? dominant_frequency(corrected.trace.channel(s.input_channel).values, trace.dt()).frequency_hz
                   : std::numeric_limits<double>::quiet_NaN());
  const ProcessingSettings filter_only{BaselineCorrection::none, s.processing.filter, s.processing.causal_filter};
  ProcessedTrace filtered = process_trace(corrected.trace, filter_only, delay_hz);

  ShotAnalysis result(std::move(filtered.trace));
  result.flags = trace.source().assumptions; // what the reader guessed, first
  result.flags.insert(result.flags.end(), corrected.flags.begin(), corrected.flags.end());
  result.notes = std::move(corrected.notes);
  result.notes.insert(result.notes.end(), filtered.notes.begin(), filtered.notes.end());
  const ShotView view = shot_view(result.processed, s.input_channel, s.output_channel);
  // One set of spectra serves the dominant frequencies and both lag-based pickers; reusing its
  // storage from shot to shot avoids page faults that cost more than the FFTs.
  thread_local ShotSpectra spectra;
  spectra.compute(view, s.window);
  result.input_frequency_hz =
      s.input_frequency_hz ? *s.input_frequency_hz : dominant_frequency(spectra, ShotChannel::input).frequency_hz;
  result.received_frequency_hz = dominant_frequency(spectra, ShotChannel::output).frequency_hz;
  result.receiver_snr_db = receiver_snr_db(corrected.trace, s.output_channel, result.received_frequency_hz);
  if (std::isnan(result.receiver_snr_db)) result.flags.push_back("snr_unknown_no_pretrigger");
  else if (result.receiver_snr_db < 4.0) result.flags.push_back("low_snr_below_4_db");

  std::vector<double> found_vs;
  for (Pick& pick : run_pickers(view, spectra, s)) {
    MethodResult m;
    m.pick = std::move(pick);
    if (m.pick.found) {
      m.travel_time_s = m.pick.travel_time_s - s.system_delay_s;
      if (m.travel_time_s > 0.0) {
        m.vs_m_s = shear_wave_velocity(s.travel_length_m, m.travel_time_s);
        m.g0_pa = small_strain_shear_modulus(s.density_kg_m3, m.vs_m_s);
        found_vs.push_back(m.vs_m_s);
      } else {
        result.flags.push_back("non_positive_travel_time:" + m.pick.method);
      }
    } else {
      result.flags.push_back("not_found:" + m.pick.method);
    }
    result.methods.push_back(std::move(m));
  }
  if (s.system_delay_s > 0.0)
    result.notes.push_back("system delay of " + detail::brief_number(s.system_delay_s) + " s subtracted from every pick");

  if (!found_vs.empty()) {
    result.median_vs_m_s = median(found_vs);
    result.median_g0_pa = small_strain_shear_modulus(s.density_kg_m3, result.median_vs_m_s);
    if (found_vs.size() >= 2) { // one method has no spread to report, not a spread of 0
      const auto [lo, hi] = std::minmax_element(found_vs.begin(), found_vs.end());
      result.method_spread_percent = 100.0 * (*hi - *lo) / result.median_vs_m_s;
      if (result.method_spread_percent > method_spread_warning_percent)
        result.flags.push_back("methods_disagree_above_10_percent");
    }
    flag_polarity_disagreement(result.methods, result.flags);
    result.l_over_lambda_input =
        travel_length_over_wavelength(s.travel_length_m, result.median_vs_m_s, result.input_frequency_hz);
    result.l_over_lambda_received =
        travel_length_over_wavelength(s.travel_length_m, result.median_vs_m_s, result.received_frequency_hz);
    flag_near_field("input", result.l_over_lambda_input, result.flags);
    flag_near_field("received", result.l_over_lambda_received, result.flags);
  } else {
    result.flags.push_back("no_travel_time");
  }
  return result;
}

StepAnalysis summarise_step(std::span<const ShotAnalysis> shots, const AnalysisSettings& s) {
  StepAnalysis step;
  if (shots.empty()) throw std::invalid_argument("step summary of no shots");
  for (std::size_t k = 0; k < shots.front().methods.size(); ++k) {
    StepMethodSummary summary;
    summary.method = shots.front().methods[k].pick.method;
    std::vector<double> vs;
    for (const auto& shot : shots)
      if (k < shot.methods.size() && std::isfinite(shot.methods[k].vs_m_s)) vs.push_back(shot.methods[k].vs_m_s);
    summary.shots_found = vs.size();
    if (!vs.empty()) {
      const RepeatSpread r = repeat_spread(vs);
      summary.mean_vs_m_s = r.mean;
      summary.spread_percent = r.spread_percent;
    }
    step.methods.push_back(summary);
  }
  std::vector<double> medians;
  for (const auto& shot : shots)
    if (std::isfinite(shot.median_vs_m_s)) medians.push_back(shot.median_vs_m_s);
  if (!medians.empty()) {
    const RepeatSpread r = repeat_spread(medians);
    step.mean_median_vs_m_s = r.mean;
    step.median_spread_percent = r.spread_percent;
    // The thesis' triplicate shots differ by less than 1.5 %: more suggests a problem.
    if (medians.size() > 1 && r.spread_percent > 1.5) step.flags.push_back("repeat_spread_above_1.5_percent");
  }
  if (shots.size() >= 2 && wanted(s, "cross_spectrum_phase")) {
    std::vector<ShotView> views;
    for (const auto& shot : shots) views.push_back(shot_view(shot.processed, s.input_channel, s.output_channel));
    try {
      step.cross_spectrum_all_shots = cross_spectrum_pick(views, s.window, s.cross_spectrum);
    } catch (const std::invalid_argument& e) {
      step.flags.push_back(std::string("cross_spectrum_all_shots_skipped: ") + e.what());
    }
  }
  return step;
}

} // namespace benderlab::signal
