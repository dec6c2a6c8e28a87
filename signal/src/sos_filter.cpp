#include "benderlab/signal/sos_filter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <iterator>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace benderlab::signal {
namespace {

// Direct Form II transposed state of one section.
struct SectionState {
  double s1 = 0.0;
  double s2 = 0.0;
};

void require_sections(const SosFilter& filter, const char* who) {
  if (filter.empty())
    throw std::invalid_argument(std::string(who) + ": the filter has no sections");
}

// One section running in Direct Form II transposed, the recursion of scipy's sosfilt.
class SectionRecursion {
public:
  SectionRecursion(const Biquad& q, const SectionState& initial)
      : q_(q), s1_(initial.s1), s2_(initial.s2) {}
  double step(double x) {
    const double y = q_.b0 * x + s1_;
    s1_ = q_.b1 * x - q_.a1 * y + s2_;
    s2_ = q_.b2 * x - q_.a2 * y;
    return y;
  }

private:
  Biquad q_;
  double s1_, s2_;
};

// Initial state of every section, for each of `Lanes` signals filtered together.
template <std::size_t Lanes>
using LaneStates = std::array<std::vector<SectionState>, Lanes>;

template <std::size_t Lanes>
std::array<SectionRecursion, Lanes> recursions(const SosFilter& filter,
                                               const LaneStates<Lanes>& initial,
                                               std::size_t section) {
  return [&]<std::size_t... lane>(std::index_sequence<lane...>) {
    return std::array<SectionRecursion, Lanes>{
        SectionRecursion(filter[section], initial[lane][section])...};
  }(std::make_index_sequence<Lanes>());
}

// A first-order section: b2 == a2 == 0, as odd Butterworth orders have one (the thesis' low-pass
// is one alone).
bool is_first_order(const Biquad& q) { return q.b2 == 0.0 && q.a2 == 0.0; }

// A first-order section, y[n] = u[n] - a1 y[n-1] with u[n] = b0 x[n] + b1 x[n-1], in place over
// `length` samples from each lane's `first`, two samples per step:
//   y[n+1] = u[n+1] - a1 y[n],   y[n+2] = (u[n+2] - a1 u[n+1]) + a1^2 y[n].
// Sample by sample (Direct Form II transposed), each y waits for the last through a multiply and
// three adds; here y[n+2] waits for y[n] through one multiply and one add, which runs the pass
// about three times as fast. The sums are grouped differently from scipy's, so the outputs differ
// from its by rounding (relative 1e-16 for a stable section; the filter tests hold them to
// scipy's within 1e-9).
template <std::size_t Lanes, class Iterator>
void run_first_order(const SosFilter& filter, const LaneStates<Lanes>& initial,
                     std::size_t section, std::array<Iterator, Lanes> first, std::size_t length) {
  if (length == 0) return;
  const Biquad q = filter[section];
  const double a1_squared = q.a1 * q.a1;
  const auto at = [&](std::size_t lane, std::size_t i) -> double& {
    return first[lane][static_cast<std::ptrdiff_t>(i)];
  };
  std::array<double, Lanes> x_last, y_last;
  for (std::size_t lane = 0; lane < Lanes; ++lane) { // the first sample from the initial state
    x_last[lane] = at(lane, 0);
    y_last[lane] = at(lane, 0) = q.b0 * x_last[lane] + initial[lane][section].s1;
  }
  std::size_t i = 1;
  for (; i + 1 < length; i += 2)
    for (std::size_t lane = 0; lane < Lanes; ++lane) {
      const double x1 = at(lane, i), x2 = at(lane, i + 1);
      const double u1 = q.b0 * x1 + q.b1 * x_last[lane];
      const double u2 = q.b0 * x2 + q.b1 * x1;
      at(lane, i) = u1 - q.a1 * y_last[lane];
      at(lane, i + 1) = y_last[lane] = (u2 - q.a1 * u1) + a1_squared * y_last[lane];
      x_last[lane] = x2;
    }
  if (i < length) // an even length leaves one sample
    for (std::size_t lane = 0; lane < Lanes; ++lane)
      at(lane, i) = (q.b0 * at(lane, i) + q.b1 * x_last[lane]) - q.a1 * y_last[lane];
}

// Runs the cascade in place over `length` samples from each lane's `first`, section after
// section, all lanes in one loop. A second-order section's recursion is latency-bound: two of
// them run in one pass, their states in registers, and the second section's work, and every
// other lane's, overlaps the first's next sample, so a pass costs little more than one recursion
// alone. Each of their outputs comes from the same operations in the same order as scipy's
// sample-by-sample loop. A first-order section runs in a pass of its own (run_first_order).
template <std::size_t Lanes, class Iterator>
void run_cascade(const SosFilter& filter, const LaneStates<Lanes>& initial,
                 std::array<Iterator, Lanes> first, std::size_t length) {
  const auto run = [&](auto... sections) {
    for (std::size_t i = 0; i < length; ++i)
      for (std::size_t lane = 0; lane < Lanes; ++lane) {
        auto& x = first[lane][static_cast<std::ptrdiff_t>(i)];
        ((x = sections[lane].step(x)), ...);
      }
  };
  for (std::size_t s = 0; s < filter.size();) {
    if (is_first_order(filter[s])) {
      run_first_order<Lanes>(filter, initial, s, first, length);
      s += 1;
    } else if (s + 1 < filter.size() && !is_first_order(filter[s + 1])) {
      run(recursions(filter, initial, s), recursions(filter, initial, s + 1));
      s += 2;
    } else {
      run(recursions(filter, initial, s));
      s += 1;
    }
  }
}

// State of each section after a unit step has settled (scipy's sosfilt_zi): section k sees the
// step scaled by the DC gains of the sections before it. Per section this solves scipy's
// lfilter_zi system (I - A^T) zi = B, which for a biquad is 2 x 2 and solved in closed form.
std::vector<SectionState> unit_step_steady_state(const SosFilter& filter) {
  std::vector<SectionState> state;
  state.reserve(filter.size());
  double scale = 1.0;
  for (std::size_t s = 0; s < filter.size(); ++s) {
    const Biquad& q = filter[s];
    const double denominator_at_dc = 1.0 + q.a1 + q.a2;
    if (denominator_at_dc == 0.0)
      throw std::invalid_argument("sosfiltfilt: section " + std::to_string(s) +
                                  " has a pole at z = 1, so it has no steady state");
    const double rhs1 = q.b1 - q.a1 * q.b0;
    const double rhs2 = q.b2 - q.a2 * q.b0;
    const double s1 = (rhs1 + rhs2) / denominator_at_dc;
    state.push_back({scale * s1, scale * (rhs2 - q.a2 * s1)});
    scale *= (q.b0 + q.b1 + q.b2) / denominator_at_dc;
  }
  return state;
}

std::vector<SectionState> scaled(std::vector<SectionState> state, double factor) {
  for (auto& st : state) {
    st.s1 *= factor;
    st.s2 *= factor;
  }
  return state;
}

// x with `edge` samples added at each end by point reflection about the end samples
// (scipy's odd_ext), which keeps the value and slope continuous at the ends.
void odd_extension(std::span<const double> x, std::size_t edge, std::vector<double>& ext) {
  const std::size_t n = x.size();
  ext.clear();
  ext.reserve(n + 2 * edge);
  for (std::size_t j = edge; j >= 1; --j) ext.push_back(2.0 * x[0] - x[j]);
  ext.insert(ext.end(), x.begin(), x.end());
  for (std::size_t j = 1; j <= edge; ++j) ext.push_back(2.0 * x[n - 1] - x[n - 1 - j]);
}

void require_padding(std::size_t samples, std::size_t edge) {
  if (samples <= edge)
    throw std::invalid_argument("sosfiltfilt: the signal has " + std::to_string(samples) +
                                " samples but needs more than padlen = " + std::to_string(edge) +
                                " (the odd edge padding on each side)");
}

// Channels of equal length, filtered `Lanes` at a time.
template <std::size_t Lanes>
using Signals = std::array<std::span<const double>, Lanes>;
template <std::size_t Lanes>
using Filtered = std::array<std::vector<double>, Lanes>;

template <std::size_t Lanes>
Filtered<Lanes> causal(const SosFilter& filter, const Signals<Lanes>& x) {
  Filtered<Lanes> y;
  std::array<std::vector<double>::iterator, Lanes> first;
  for (std::size_t lane = 0; lane < Lanes; ++lane) {
    y[lane].assign(x[lane].begin(), x[lane].end());
    first[lane] = y[lane].begin();
  }
  LaneStates<Lanes> rest;
  rest.fill(std::vector<SectionState>(filter.size()));
  run_cascade<Lanes>(filter, rest, first, x.front().size());
  return y;
}

template <std::size_t Lanes>
Filtered<Lanes> zero_phase(const SosFilter& filter, const Signals<Lanes>& x, std::size_t edge) {
  const std::size_t n = x.front().size();
  require_padding(n, edge);
  const std::vector<SectionState> steady = unit_step_steady_state(filter);
  // The padded signals are scratch, reused from call to call: this runs thousands of times per
  // second on long traces, where fresh allocations of this size cost more than the filter.
  thread_local std::array<std::vector<double>, Lanes> ext;
  LaneStates<Lanes> forward_start, backward_start;
  std::array<std::vector<double>::iterator, Lanes> forward;
  std::array<std::vector<double>::reverse_iterator, Lanes> backward;
  for (std::size_t lane = 0; lane < Lanes; ++lane) {
    odd_extension(x[lane], edge, ext[lane]);
    forward_start[lane] = scaled(steady, ext[lane].front());
    forward[lane] = ext[lane].begin();
  }
  run_cascade<Lanes>(filter, forward_start, forward, n + 2 * edge);
  for (std::size_t lane = 0; lane < Lanes; ++lane) {
    backward_start[lane] = scaled(steady, ext[lane].back());
    backward[lane] = ext[lane].rbegin();
  }
  run_cascade<Lanes>(filter, backward_start, backward, n + 2 * edge);
  Filtered<Lanes> y;
  for (std::size_t lane = 0; lane < Lanes; ++lane) {
    const auto body = ext[lane].begin() + static_cast<std::ptrdiff_t>(edge);
    y[lane].assign(body, body + static_cast<std::ptrdiff_t>(n));
  }
  return y;
}

// Every channel through `filtering`, two channels per call where it can: two independent
// recursions in one loop take hardly longer than one (see run_cascade).
template <class Filtering>
Trace filter_every_channel(const Trace& trace, Filtering filtering) {
  const std::vector<Channel>& in = trace.channels();
  std::vector<Channel> filtered;
  filtered.reserve(in.size());
  std::size_t c = 0;
  for (; c + 1 < in.size(); c += 2) {
    auto [first, second] = filtering(Signals<2>{in[c].values, in[c + 1].values});
    filtered.push_back({in[c].name, in[c].unit, std::move(first)});
    filtered.push_back({in[c + 1].name, in[c + 1].unit, std::move(second)});
  }
  if (c < in.size()) {
    auto [only] = filtering(Signals<1>{in[c].values});
    filtered.push_back({in[c].name, in[c].unit, std::move(only)});
  }
  return trace.with_channels(std::move(filtered));
}

} // namespace

std::vector<double> sosfilt(const SosFilter& filter, std::span<const double> x) {
  require_sections(filter, "sosfilt");
  return std::move(causal<1>(filter, {x}).front());
}

std::size_t default_padlen(const SosFilter& filter) {
  require_sections(filter, "sosfiltfilt");
  // scipy counts first-order sections (b2 == 0 or a2 == 0) as one tap shorter.
  const auto b2_zero =
      std::count_if(filter.begin(), filter.end(), [](const Biquad& q) { return q.b2 == 0.0; });
  const auto a2_zero =
      std::count_if(filter.begin(), filter.end(), [](const Biquad& q) { return q.a2 == 0.0; });
  const std::size_t taps =
      2 * filter.size() + 1 - static_cast<std::size_t>(std::min(b2_zero, a2_zero));
  return 3 * taps;
}

std::vector<double> sosfiltfilt(const SosFilter& filter, std::span<const double> x,
                                std::optional<std::size_t> padlen) {
  require_sections(filter, "sosfiltfilt");
  return std::move(zero_phase<1>(filter, {x}, padlen ? *padlen : default_padlen(filter)).front());
}

Trace filter_causal(const Trace& trace, const SosFilter& filter) {
  require_sections(filter, "sosfilt");
  return filter_every_channel(trace, [&](const auto& x) { return causal(filter, x); });
}

Trace filter_zero_phase(const Trace& trace, const SosFilter& filter) {
  const std::size_t edge = default_padlen(filter);
  return filter_every_channel(trace, [&](const auto& x) { return zero_phase(filter, x, edge); });
}

FrequencyResponse frequency_response(const SosFilter& filter, double frequency_hz,
                                     double sampling_rate_hz) {
  require_sections(filter, "frequency_response");
  if (!std::isfinite(sampling_rate_hz) || sampling_rate_hz <= 0.0) {
    std::ostringstream msg;
    msg << "frequency_response: sampling rate must be finite and > 0, got " << sampling_rate_hz
        << " Hz";
    throw std::invalid_argument(msg.str());
  }
  if (!(frequency_hz >= 0.0 && frequency_hz <= sampling_rate_hz / 2.0)) {
    std::ostringstream msg;
    msg << "frequency_response: frequency " << frequency_hz << " Hz must lie in [0, fs/2] = [0, "
        << sampling_rate_hz / 2.0 << "] Hz";
    throw std::invalid_argument(msg.str());
  }
  using Complex = std::complex<double>;
  const double omega = 2.0 * std::numbers::pi * frequency_hz / sampling_rate_hz; // rad/sample
  const Complex z1 = std::polar(1.0, -omega);                                    // z^-1
  const Complex z2 = std::polar(1.0, -2.0 * omega);                              // z^-2
  // For P = sum_k p_k z^-k on the unit circle, the group delay of P is Re(sum_k k p_k z^-k / P)
  // samples; a section's delay is its numerator's minus its denominator's.
  Complex response = 1.0;
  double delay_samples = 0.0;
  for (std::size_t s = 0; s < filter.size(); ++s) {
    const Biquad& q = filter[s];
    const Complex numerator = q.b0 + q.b1 * z1 + q.b2 * z2;
    const Complex denominator = 1.0 + q.a1 * z1 + q.a2 * z2;
    // Relative to the coefficient size, below 1e-8 the delay loses its digits to rounding.
    if (std::abs(numerator) <= 1e-8 * (std::abs(q.b0) + std::abs(q.b1) + std::abs(q.b2))) {
      std::ostringstream msg;
      msg << "frequency_response: the group delay is undefined at " << frequency_hz
          << " Hz: section " << s << " blocks that frequency (a zero on the unit circle)";
      throw std::domain_error(msg.str());
    }
    response *= numerator / denominator;
    delay_samples += ((q.b1 * z1 + 2.0 * q.b2 * z2) / numerator).real() -
                     ((q.a1 * z1 + 2.0 * q.a2 * z2) / denominator).real();
  }
  return {std::abs(response), std::arg(response), delay_samples / sampling_rate_hz};
}

} // namespace benderlab::signal
