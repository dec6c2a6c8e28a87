#include "benderlab/signal/cross_correlation.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include "conjugate_product.hpp"
#include "fft_plan_cache.hpp"
#include "peak_search.hpp"
#include "pick_support.hpp"

namespace benderlab::signal {

namespace {

using Complex = std::complex<double>;
using detail::FftwArray;

// c[l] = sum_n output[(n + l) mod N] * input[n] from the two length-N spectra, times N (the
// inverse FFT is not normalised). Lag -l lands at N - l. Buffers are reused from call to call on
// each thread, so steady-state picking allocates nothing.
const FftwArray<double>& circular_correlation(const detail::RealFft& fft,
                                              std::span<const Complex> input,
                                              std::span<const Complex> output) {
  thread_local FftwArray<Complex> product;
  thread_local FftwArray<double> correlation;
  product.resize(fft.bins());
  correlation.resize(fft.size());
  for (std::size_t k = 0; k < fft.bins(); ++k) product[k] = detail::conj_times(input[k], output[k]);
  fft.inverse(product, correlation);
  return correlation;
}

// Fills a pick from the correlation peak at lag `lag` (samples); cc holds normalised-to-sum
// correlation values for lags lag - 1 .. lag + 1 in order.
void fill_pick(Pick& pick, double dt_s, std::span<const double> cc, std::size_t lag, double norm) {
  const auto [offset, value] = detail::parabolic_vertex(cc[0], cc[1], cc[2]);
  pick.found = true;
  pick.travel_time_s = (static_cast<double>(lag) + offset) * dt_s;
  pick.polarity = value < 0.0 ? -1 : 1;
  pick.quality = norm > 0.0 ? std::min(1.0, std::abs(value) / norm) : 0.0;
  pick.note = "normalised cc " + detail::brief_number(norm > 0.0 ? value / norm : 0.0) +
              " at lag " + detail::brief_number(static_cast<double>(lag) + offset) + " samples";
}

} // namespace

std::vector<double> cross_correlate(std::span<const double> output, std::span<const double> input) {
  if (output.empty() || input.empty())
    throw std::invalid_argument("cross_correlate: both sequences need at least one sample (got " +
                                std::to_string(output.size()) + " and " +
                                std::to_string(input.size()) + ")");
  const std::size_t full = output.size() + input.size() - 1;
  const detail::RealFft fft(detail::fft_good_size(full));
  thread_local FftwArray<double> padded;
  thread_local FftwArray<Complex> input_spectrum, output_spectrum;
  padded.resize(fft.size());
  input_spectrum.resize(fft.bins());
  output_spectrum.resize(fft.bins());
  detail::load_padded(input, 0.0, padded, fft.size());
  fft.forward(padded, input_spectrum);
  detail::load_padded(output, 0.0, padded, fft.size());
  fft.forward(padded, output_spectrum);
  const FftwArray<double>& c = circular_correlation(fft, {input_spectrum.data(), fft.bins()},
                                                    {output_spectrum.data(), fft.bins()});
  std::vector<double> result(full);
  const double scale = 1.0 / static_cast<double>(fft.size());
  for (std::size_t k = 0; k < full; ++k) {
    // Lag k - (input.size() - 1): negative lags wrap to the end of the circular result.
    const std::size_t at =
        k + 1 >= input.size() ? k + 1 - input.size() : fft.size() + k + 1 - input.size();
    result[k] = c[at] * scale;
  }
  return result;
}

CrossCorrelationPicks cross_correlation_picks(const ShotView& shot, const TravelTimeWindow& window,
                                              const CrossCorrelationOptions& options) {
  detail::validate_shot("cross_correlation", shot);
  detail::validate_window("cross_correlation", shot, window);
  thread_local ShotSpectra spectra; // reused: fresh buffers per shot would cost page faults
  spectra.compute(shot, window);
  return cross_correlation_picks(spectra, window, options);
}

CrossCorrelationPicks cross_correlation_picks(const ShotSpectra& spectra,
                                              const TravelTimeWindow& window,
                                              const CrossCorrelationOptions& options) {
  constexpr const char* method = "cross_correlation";
  if (!(options.major_fraction > 0.0 && options.major_fraction <= 1.0))
    throw std::invalid_argument(std::string(method) + ": major_fraction must lie in (0, 1], got " +
                                detail::brief_number(options.major_fraction));
  detail::require_spectra(method, spectra);
  detail::validate_window(method, spectra.samples(), spectra.dt_s(), window);
  const detail::IndexRange lags = detail::lag_range(spectra.samples(), spectra.dt_s(), window);
  if (lags.end > spectra.max_lag())
    throw std::invalid_argument(std::string(method) + ": the spectra were padded for lags up to " +
                                std::to_string(spectra.max_lag() - 1) + " samples, the window " +
                                "reaches lag " + std::to_string(lags.end - 1) +
                                ": compute them for this window");

  CrossCorrelationPicks picks{detail::unfound_pick("cross_correlation_first_major"),
                              detail::unfound_pick("cross_correlation_global")};
  if (lags.empty()) {
    picks.first_major.note = picks.global.note = "travel-time window holds no whole lag";
    return picks;
  }
  const detail::RealFft fft(spectra.fft_size());
  const FftwArray<double>& correlation = circular_correlation(
      fft, spectra.spectrum(ShotChannel::input), spectra.spectrum(ShotChannel::output));

  // cc[j] = correlation at lag lags.begin + j - 1, j = 0 .. size - 1: the window's lags plus one
  // neighbour on each side for the parabola (lag -1 wraps to the end of the circular result).
  thread_local std::vector<double> cc;
  cc.resize(lags.end - lags.begin + 2);
  const double scale = 1.0 / static_cast<double>(fft.size());
  for (std::size_t j = 0; j < cc.size(); ++j) {
    const std::size_t lag_plus_one = lags.begin + j;
    cc[j] = scale * correlation[lag_plus_one == 0 ? fft.size() - 1 : lag_plus_one - 1];
  }
  const double norm =
      std::sqrt(spectra.energy(ShotChannel::input) * spectra.energy(ShotChannel::output));
  const auto magnitude = [](double v) { return std::abs(v); };
  const auto is_local_max = [&](std::size_t j) {
    return magnitude(cc[j]) > magnitude(cc[j - 1]) && magnitude(cc[j]) >= magnitude(cc[j + 1]);
  };
  const std::span<const double> around(cc);
  const auto pick_at = [&](Pick& pick, std::size_t j) {
    fill_pick(pick, spectra.dt_s(), around.subspan(j - 1, 3), lags.begin + j - 1, norm);
  };

  const std::size_t best =
      detail::first_largest({1, cc.size() - 1}, [&](std::size_t j) { return magnitude(cc[j]); });
  const double global = magnitude(cc[best]);
  if (global == 0.0) {
    picks.first_major.note = picks.global.note = "input and output are uncorrelated in the window";
    return picks;
  }
  if (is_local_max(best))
    pick_at(picks.global, best);
  else
    picks.global.note = "largest |cc| in the window lies on its edge and grows outside it";

  const bool global_positive = cc[best] > 0.0;
  for (std::size_t j = 1; j + 1 < cc.size(); ++j) {
    if ((cc[j] > 0.0) != global_positive || magnitude(cc[j]) < options.major_fraction * global ||
        !is_local_max(j))
      continue;
    pick_at(picks.first_major, j);
    picks.first_major.note +=
        " (first same-sign |cc| peak >= " + detail::brief_number(100.0 * options.major_fraction) +
        " % of the window's largest)";
    return picks;
  }
  picks.first_major.note = "no local maximum of |cc| with the global peak's sign reaches " +
                           detail::brief_number(100.0 * options.major_fraction) +
                           " % of it in the window";
  return picks;
}

} // namespace benderlab::signal
