#pragma once
// Checks and small measurements that every travel-time picker shares: input validation,
// pre-trigger baseline and noise, and conversions between times, sample indices and lags.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "benderlab/signal/pick.hpp"
#include "benderlab/signal/shot_spectra.hpp"

namespace benderlab::signal::detail {

// Throws std::invalid_argument("<method>: <name> sample <i> is not finite (<value>)").
void require_finite_samples(std::string_view method, std::string_view name,
                            std::span<const double> channel);

// Throw std::invalid_argument("<method>: <what is wrong>") for unequal or too short channels,
// a bad time base, non-finite samples, or a window that is empty or starts after the record.
void validate_shot(std::string_view method, const ShotView& shot);
void validate_window(std::string_view method, std::size_t samples, double dt_s,
                     const TravelTimeWindow& window);
inline void validate_window(std::string_view method, const ShotView& shot,
                            const TravelTimeWindow& window) {
  validate_window(method, shot.input.size(), shot.dt_s, window);
}

// Fewer pre-trigger samples than this give no usable noise estimate: baseline 0, sigma 0.
inline constexpr std::size_t min_pretrigger_samples = 16;

// Median of non-empty values, reordering them (mean of the middle two for an even count).
double median_in_place(std::vector<double>& values);

// Baseline (median) and noise (1.4826 x median absolute deviation: the standard deviation for
// Gaussian noise, unmoved by the few pulse samples a trigger set on a rising edge lets in).
struct NoiseFloor {
  double baseline = 0.0;
  double sigma = 0.0;
  std::size_t samples = 0; // pre-trigger samples used; 0 when there were too few
};
NoiseFloor pretrigger_noise(std::span<const double> channel, const ShotView& shot);
// Just NoiseFloor::baseline, for pickers that need no sigma (it costs a second median).
double pretrigger_baseline(std::span<const double> channel, const ShotView& shot);

// channel - baseline, into `out` (resized to the channel's length).
void subtract_baseline(std::span<const double> channel, double baseline, std::vector<double>& out);

struct IndexRange {
  std::size_t begin = 0; // first index
  std::size_t end = 0;   // one past the last index
  bool empty() const { return begin >= end; }
};

// Indices of the samples whose time lies in [from_s, to_s], clipped to the record.
IndexRange samples_between(const ShotView& shot, double from_s, double to_s);

// Throws std::invalid_argument("<method>: ...") for empty spectra.
void require_spectra(std::string_view method, const ShotSpectra& spectra);

// Lags in samples (>= 0) that fall inside the travel-time window, clipped to a record of
// `samples` samples.
IndexRange lag_range(std::size_t samples, double dt_s, const TravelTimeWindow& window);

inline double time_at(const ShotView& shot, double fractional_index) {
  return shot.t0_s + fractional_index * shot.dt_s;
}

// A not-found pick of the named method, to be filled in.
inline Pick unfound_pick(std::string method) {
  Pick pick;
  pick.method = std::move(method);
  return pick;
}

// Short human-readable number for notes, e.g. "1.012e-03".
std::string brief_number(double value);

} // namespace benderlab::signal::detail
