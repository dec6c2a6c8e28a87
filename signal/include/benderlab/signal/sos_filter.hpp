#pragma once
// IIR filters as cascades of second-order sections (biquads), the numerically robust form that
// scipy.signal uses (sosfilt, sosfiltfilt). Applying a filter never changes its input.
//
// A causal filter delays the signal, and the delay depends on frequency: pick a travel time on a
// causally filtered trace and it is late by about group_delay_s at the pulse frequency.
// The zero-phase filter has no delay but is not causal (energy can appear before the first
// arrival), so each choice has a cost the user should see.
#include "benderlab/signal/trace.hpp"

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace benderlab::signal {

// H(z) = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2); a0 is normalised to 1.
struct Biquad {
  double b0, b1, b2, a1, a2;
};

// Sections applied in order; the first one carries the overall gain.
using SosFilter = std::vector<Biquad>;

// Causal filtering from rest (zero initial state), Direct Form II transposed per section:
// the same recursion as scipy.signal.sosfilt(sos, x) (a first-order section, b2 == a2 == 0,
// runs two samples per step: the same up to rounding). Throws std::invalid_argument when the
// filter has no section.
std::vector<double> sosfilt(const SosFilter& filter, std::span<const double> x);

// Zero-phase forward-backward filtering as scipy.signal.sosfiltfilt(sos, x, padtype='odd',
// padlen=padlen): odd extension of padlen samples at each end, each pass started in the steady
// state of its first sample (scipy's sosfilt_zi). Without padlen, scipy's default
// 3 * (2 * sections + 1 - min(#sections with b2 == 0, #sections with a2 == 0)) is used.
// Throws std::invalid_argument when x has no more than padlen samples (scipy raises too).
std::vector<double> sosfiltfilt(const SosFilter& filter, std::span<const double> x,
                                std::optional<std::size_t> padlen = std::nullopt);

// scipy's default sosfiltfilt edge padding for this filter, in samples.
std::size_t default_padlen(const SosFilter& filter);

// Every channel filtered with the same filter; time base, names, units and source are kept.
// The filter must have been designed for trace.sampling_rate_hz().
Trace filter_causal(const Trace& trace, const SosFilter& filter);
Trace filter_zero_phase(const Trace& trace, const SosFilter& filter);

// The filter's response to a sine of frequency_hz, sampled at sampling_rate_hz.
struct FrequencyResponse {
  double magnitude;     // |H|, 1 = unchanged amplitude
  double phase_rad;     // arg H in (-pi, pi]
  double group_delay_s; // -d(phase)/d(omega): how late a narrow-band pulse comes out, seconds
};

// Throws std::invalid_argument unless 0 <= frequency_hz <= sampling_rate_hz / 2 and the
// rate is finite and > 0, and std::domain_error where the group delay is undefined because the
// filter blocks that frequency completely (a zero on the unit circle, e.g. a low-pass at fs/2).
FrequencyResponse frequency_response(const SosFilter& filter, double frequency_hz,
                                     double sampling_rate_hz);

} // namespace benderlab::signal
