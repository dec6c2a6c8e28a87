#pragma once
// Stacking: the sample-by-sample average of repeated shots of the same test. Noise that is
// independent from shot to shot drops as 1/sqrt(N); the repeatable wave stays.
#include "benderlab/signal/trace.hpp"

#include <span>

namespace benderlab::signal {

// The average of the shots. They must share the time base (dt within 1e-9 relative, t0 within
// 1 % of a sample, so that sample i is the same instant in every shot), the length, and the
// channel names and units in the same order; otherwise std::invalid_argument names the first
// mismatch and the shot. The result keeps the first shot's time base, channels and source.
// Throws std::invalid_argument for an empty list.
Trace stack(std::span<const Trace> shots);

} // namespace benderlab::signal
