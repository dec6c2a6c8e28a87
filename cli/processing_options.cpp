#include "processing_options.hpp"

#include "cli_checks.hpp"
#include "command.hpp"

#include "benderlab/signal/shot_analysis.hpp"
#include "benderlab/signal/spectrum.hpp"

#include <algorithm>
#include <cmath>

namespace benderlab::cli {

void ProcessingOptions::add_options(CLI::App& app) {
  app.add_option("--baseline", baseline, "Base-line correction: none, mean (pre-trigger mean) or trend")
      ->check(CLI::IsMember({"none", "mean", "trend"}))
      ->capture_default_str();
  auto* lp = app.add_option("--lowpass", lowpass_hz, "Butterworth low-pass cutoff (Hz)")->check(positive_finite);
  auto* hp = app.add_option("--highpass", highpass_hz, "Butterworth high-pass cutoff (Hz)")->check(positive_finite);
  auto* bp = app.add_option("--bandpass", bandpass_hz, "Butterworth band-pass edges LOW,HIGH (Hz)")
                 ->expected(2)
                 ->delimiter(',')
                 ->check(positive_finite);
  auto* none = app.add_flag("--no-filter", no_filter, "Do not filter (default: order-1 low-pass at 5x the drive frequency)");
  lp->excludes(hp)->excludes(bp)->excludes(none);
  hp->excludes(bp)->excludes(none);
  bp->excludes(none);
  app.add_option("--order", order, "Butterworth order, 1 to 8 (also of the default low-pass)")
      ->check(CLI::Range(1, 8))
      ->capture_default_str()
      ->excludes(none);
  app.add_flag("--causal", causal, "Causal (one-pass) filtering, which delays the signal (default: zero-phase)")
      ->excludes(none);
  app.add_option("--frequency", frequency_hz, "Drive (input) frequency in Hz, when known")
      ->check(plausible({50.0, 1e10, "Hz", "a frequency in kHz? give it in Hz", ""}));
}

namespace {

signal::BaselineCorrection baseline_correction(const std::string& name) {
  if (name == "none") return signal::BaselineCorrection::none;
  if (name == "trend") return signal::BaselineCorrection::linear_trend;
  return signal::BaselineCorrection::pretrigger_mean;
}

} // namespace

signal::ProcessingSettings ProcessingOptions::settings(const signal::Trace& trace,
                                                       const std::string& input_channel) const {
  signal::ProcessingSettings s;
  s.baseline = baseline_correction(baseline);
  s.filter = filter(trace, input_channel);
  s.causal_filter = causal;
  return s;
}

std::optional<signal::ButterworthSpec> ProcessingOptions::filter(const signal::Trace& trace,
                                                                 const std::string& input_channel) const {
  using signal::ButterworthSpec;
  if (no_filter) return std::nullopt;
  if (lowpass_hz) return ButterworthSpec::lowpass(order, *lowpass_hz);
  if (highpass_hz) return ButterworthSpec::highpass(order, *highpass_hz);
  if (bandpass_hz.size() == 2) return ButterworthSpec::bandpass(order, bandpass_hz[0], bandpass_hz[1]);
  const double drive_hz = drive_frequency_hz(trace, input_channel);
  if (!std::isfinite(drive_hz)) return std::nullopt; // a flat input: nothing to set a cutoff from
  signal::ButterworthSpec spec = signal::thesis_lowpass(drive_hz);
  spec.order = order;
  spec.high_hz = std::min(spec.high_hz, 0.4 * trace.sampling_rate_hz());
  return spec;
}

void ProcessingOptions::check() const {
  if (bandpass_hz.size() == 2 && !(bandpass_hz[0] < bandpass_hz[1]))
    throw UsageError("--bandpass " + std::to_string(bandpass_hz[0]) + "," + std::to_string(bandpass_hz[1]) +
                     ": the low edge must be below the high edge (Hz)");
}

double ProcessingOptions::drive_frequency_hz(const signal::Trace& trace, const std::string& input_channel) const {
  if (frequency_hz) return *frequency_hz;
  return signal::dominant_frequency(trace.channel(input_channel).values, trace.dt()).frequency_hz;
}

} // namespace benderlab::cli
