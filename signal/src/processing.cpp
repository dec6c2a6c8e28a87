#include "benderlab/signal/processing.hpp"

#include "benderlab/signal/baseline.hpp"
#include "benderlab/signal/sos_filter.hpp"
#include "pick_support.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace benderlab::signal {
namespace {

// The trace with its base line removed; nothing (no copy) when it is left as it is.
std::optional<Trace> corrected_baseline(const Trace& raw, BaselineCorrection mode,
                                        std::vector<std::string>& notes, std::vector<std::string>& flags) {
  if (mode == BaselineCorrection::none) return std::nullopt;
  const double trigger_s = raw.source().trigger_time_s.value_or(0.0);
  if (pretrigger_sample_count(raw) < 2) {
    flags.push_back("baseline_not_corrected");
    notes.push_back("base line not corrected: fewer than 2 samples precede the trigger at " +
                    detail::brief_number(trigger_s) + " s");
    return std::nullopt;
  }
  if (mode == BaselineCorrection::pretrigger_mean) {
    notes.push_back("base line: pre-trigger mean subtracted");
    return subtract_pretrigger_mean(raw, trigger_s);
  }
  notes.push_back("base line: pre-trigger linear trend subtracted");
  return remove_linear_trend(raw, trigger_s);
}

const char* band_name(FilterBand band) {
  switch (band) {
  case FilterBand::lowpass: return "low-pass";
  case FilterBand::highpass: return "high-pass";
  case FilterBand::bandpass: return "band-pass";
  }
  return "?";
}

} // namespace

std::size_t pretrigger_sample_count(const Trace& t) {
  return t.samples_before(t.source().trigger_time_s.value_or(0.0));
}

ProcessedTrace process_trace(const Trace& trace, const ProcessingSettings& s, double delay_frequency_hz) {
  // Each step makes a new trace from the last one; none copies a trace it does not change.
  std::vector<std::string> notes, flags;
  std::optional<Trace> corrected = corrected_baseline(trace, s.baseline, notes, flags);
  const Trace& input = corrected ? *corrected : trace;
  if (!s.filter) return {corrected ? std::move(*corrected) : trace, std::move(notes), std::move(flags)};
  const SosFilter sos = design_butterworth(*s.filter, trace.sampling_rate_hz());
  std::string what = "Butterworth " + std::string(band_name(s.filter->band)) + " of order " +
                     std::to_string(s.filter->order) + " on every channel";
  if (!s.causal_filter) {
    notes.push_back(what + ", zero-phase (forward-backward): no delay");
    return {filter_zero_phase(input, sos), std::move(notes), std::move(flags)};
  }
  what += ", causal: it delays every channel";
  if (std::isfinite(delay_frequency_hz) && delay_frequency_hz > 0.0 &&
      delay_frequency_hz < 0.5 * trace.sampling_rate_hz()) {
    const double delay = frequency_response(sos, delay_frequency_hz, trace.sampling_rate_hz()).group_delay_s;
    what += " by about " + detail::brief_number(delay) + " s at " + detail::brief_number(delay_frequency_hz) +
            " Hz (travel times cancel it only as far as input and output share that frequency)";
  }
  notes.push_back(what);
  return {filter_causal(input, sos), std::move(notes), std::move(flags)};
}

} // namespace benderlab::signal
