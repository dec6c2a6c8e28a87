#pragma once
// The processing a bender-element trace goes through before travel times are picked:
// base-line correction, then one Butterworth filter applied to every channel (applying the same
// filter to input and output keeps their relative timing). Returns what was done in words.
#include "benderlab/signal/butterworth.hpp"
#include "benderlab/signal/trace.hpp"

#include <optional>
#include <string>
#include <vector>

namespace benderlab::signal {

enum class BaselineCorrection {
  none,
  pretrigger_mean, // subtract the mean of the samples before the trigger (default)
  linear_trend,    // subtract a straight line fitted to the samples before the trigger
};

struct ProcessingSettings {
  BaselineCorrection baseline = BaselineCorrection::pretrigger_mean;
  std::optional<ButterworthSpec> filter; // none: no filtering
  bool causal_filter = false;            // default zero-phase (forward-backward)
};

struct ProcessedTrace {
  Trace trace;
  std::vector<std::string> notes; // e.g. the delay a causal filter causes
  std::vector<std::string> flags; // e.g. "baseline_not_corrected"
};

// Samples recorded before the trigger (SourceInfo::trigger_time_s, 0 s when unknown): the
// receiver's noise record.
std::size_t pretrigger_sample_count(const Trace& trace);

// The trigger is SourceInfo::trigger_time_s (0 s when unknown); with fewer than 2 samples
// before it the base line is left alone and flagged. `delay_frequency_hz`, when finite, is the
// frequency at which a causal filter's delay is reported. Throws std::invalid_argument for a
// filter that cannot be designed at the trace's sampling rate.
ProcessedTrace process_trace(const Trace& trace, const ProcessingSettings& settings,
                             double delay_frequency_hz);

} // namespace benderlab::signal
