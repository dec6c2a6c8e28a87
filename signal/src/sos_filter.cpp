#include "benderlab/signal/sos_filter.hpp"

#include <algorithm>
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

// Runs the cascade over [first, last) in place, two sections per pass: their states then live
// in registers, and the second section's work overlaps the first's next sample, which halves
// the time of a latency-bound recursion. Each output still comes from the same operations in
// the same order as scipy's sample-by-sample loop, so the result does not change.
template <class Iterator>
void run_cascade(const SosFilter& filter, const std::vector<SectionState>& initial, Iterator first,
                 Iterator last) {
  std::size_t s = 0;
  for (; s + 1 < filter.size(); s += 2) {
    SectionRecursion a(filter[s], initial[s]);
    SectionRecursion b(filter[s + 1], initial[s + 1]);
    for (Iterator it = first; it != last; ++it) *it = b.step(a.step(*it));
  }
  if (s < filter.size()) {
    SectionRecursion a(filter[s], initial[s]);
    for (Iterator it = first; it != last; ++it) *it = a.step(*it);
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
std::vector<double> odd_extension(std::span<const double> x, std::size_t edge) {
  const std::size_t n = x.size();
  std::vector<double> ext;
  ext.reserve(n + 2 * edge);
  for (std::size_t j = edge; j >= 1; --j) ext.push_back(2.0 * x[0] - x[j]);
  ext.insert(ext.end(), x.begin(), x.end());
  for (std::size_t j = 1; j <= edge; ++j) ext.push_back(2.0 * x[n - 1] - x[n - 1 - j]);
  return ext;
}

template <class Filtering> Trace filter_every_channel(const Trace& trace, Filtering filtering) {
  std::vector<Channel> filtered;
  filtered.reserve(trace.channels().size());
  for (const Channel& c : trace.channels())
    filtered.push_back({c.name, c.unit, filtering(std::span<const double>(c.values))});
  return trace.with_channels(std::move(filtered));
}

} // namespace

std::vector<double> sosfilt(const SosFilter& filter, std::span<const double> x) {
  require_sections(filter, "sosfilt");
  std::vector<double> y(x.begin(), x.end());
  run_cascade(filter, std::vector<SectionState>(filter.size()), y.begin(), y.end());
  return y;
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
  const std::size_t edge = padlen ? *padlen : default_padlen(filter);
  if (x.size() <= edge)
    throw std::invalid_argument("sosfiltfilt: the signal has " + std::to_string(x.size()) +
                                " samples but needs more than padlen = " + std::to_string(edge) +
                                " (the odd edge padding on each side)");
  const std::vector<SectionState> steady = unit_step_steady_state(filter);
  std::vector<double> ext = odd_extension(x, edge);
  run_cascade(filter, scaled(steady, ext.front()), ext.begin(), ext.end());
  run_cascade(filter, scaled(steady, ext.back()), ext.rbegin(), ext.rend());
  // Dropping the padding in place keeps this at one allocation per call (it runs thousands of
  // times per second on long traces, where allocations of this size cost more than the filter).
  ext.erase(ext.begin(), ext.begin() + static_cast<std::ptrdiff_t>(edge));
  ext.resize(x.size());
  return ext;
}

Trace filter_causal(const Trace& trace, const SosFilter& filter) {
  return filter_every_channel(trace, [&](std::span<const double> x) { return sosfilt(filter, x); });
}

Trace filter_zero_phase(const Trace& trace, const SosFilter& filter) {
  return filter_every_channel(trace,
                              [&](std::span<const double> x) { return sosfiltfilt(filter, x); });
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
