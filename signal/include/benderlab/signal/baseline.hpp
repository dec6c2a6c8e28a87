#pragma once
// Base-line correction of bender-element records (the thesis corrects the base line before
// picking travel times). Offsets and drifts are estimated on the pre-trigger samples, where the
// receiver has not yet seen the wave, and removed from every sample of every channel.
// All functions return new traces; the fit uses the sample index as abscissa, which is the time
// axis up to the affine map t = t0 + i dt.
#include "benderlab/signal/trace.hpp"

namespace benderlab::signal {

// Subtracts from each channel the mean of its samples with time < trigger_time_s.
// Throws std::invalid_argument naming the trigger time and t0 when fewer than 2 samples
// precede the trigger (or the trigger time is not finite).
Trace subtract_pretrigger_mean(const Trace& trace, double trigger_time_s);

// Subtracts from each channel the least-squares straight line fitted to its samples with
// time < trigger_time_s (an offset plus a linear drift). Same errors as above.
Trace remove_linear_trend(const Trace& trace, double trigger_time_s);

// Same, with the line fitted over the whole record, as scipy.signal.detrend(type='linear').
// Throws std::invalid_argument for a trace of fewer than 2 samples.
Trace remove_linear_trend(const Trace& trace);

} // namespace benderlab::signal
