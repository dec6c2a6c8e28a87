#include "benderlab/signal/cross_spectrum.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "conjugate_product.hpp"
#include "peak_search.hpp"
#include "pick_support.hpp"

namespace benderlab::signal {

namespace {

constexpr const char* method = "cross_spectrum_phase";

using Complex = std::complex<double>;

void validate_options(const CrossSpectrumOptions& options) {
  if (!(options.band_fraction > 0.0 && options.band_fraction < 1.0))
    throw std::invalid_argument(std::string(method) + ": band_fraction must lie in (0, 1), got " +
                                detail::brief_number(options.band_fraction));
  if (!(options.min_coherence >= 0.0 && options.min_coherence <= 1.0))
    throw std::invalid_argument(std::string(method) + ": min_coherence must lie in [0, 1], got " +
                                detail::brief_number(options.min_coherence));
}

void validate_spectra(std::span<const ShotSpectra> shots, const TravelTimeWindow& window) {
  if (shots.empty()) throw std::invalid_argument(std::string(method) + ": no shot given");
  for (const ShotSpectra& shot : shots) detail::require_spectra(method, shot);
  const ShotSpectra& first = shots.front();
  detail::validate_window(method, first.samples(), first.dt_s(), window);
  const detail::IndexRange lags = detail::lag_range(first.samples(), first.dt_s(), window);
  if (lags.end > first.max_lag())
    throw std::invalid_argument(
        std::string(method) + ": the spectra were padded for delays up to " +
        std::to_string(first.max_lag() - 1) + " samples, the window reaches " +
        std::to_string(lags.end - 1) + ": compute them for this window");
  for (std::size_t i = 1; i < shots.size(); ++i)
    if (shots[i].samples() != first.samples() || shots[i].fft_size() != first.fft_size() ||
        std::abs(shots[i].dt_s() - first.dt_s()) > 1e-9 * first.dt_s())
      throw std::invalid_argument(
          std::string(method) + ": shot " + std::to_string(i) + " has " +
          std::to_string(shots[i].samples()) + " samples at dt " +
          detail::brief_number(shots[i].dt_s()) + " s (FFT length " +
          std::to_string(shots[i].fft_size()) + "), shot 0 has " + std::to_string(first.samples()) +
          " at " + detail::brief_number(first.dt_s()) + " s (FFT length " +
          std::to_string(first.fft_size()) +
          "): shots averaged together must share their time base and window");
}

// Shot-averaged spectra on the bins of one FFT length. Sums, not means: the averaging constant
// cancels in the coherence and the phase.
struct AveragedSpectra {
  std::vector<Complex> cross; // sum of conj(X) Y
  std::vector<double> input;  // sum of |X|^2
  std::vector<double> output; // sum of |Y|^2

  double coherence(std::size_t k) const {
    const double denominator = input[k] * output[k];
    return denominator > 0.0 ? std::norm(cross[k]) / denominator : 0.0;
  }
};

void average_spectra(std::span<const ShotSpectra> shots, AveragedSpectra& spectra) {
  const std::size_t bins = shots.front().spectrum(ShotChannel::input).size();
  spectra.cross.assign(bins, Complex{});
  spectra.input.assign(bins, 0.0);
  spectra.output.assign(bins, 0.0);
  for (const ShotSpectra& shot : shots) {
    const auto x = shot.spectrum(ShotChannel::input);
    const auto y = shot.spectrum(ShotChannel::output);
    for (std::size_t k = 0; k < bins; ++k) {
      spectra.cross[k] += detail::conj_times(x[k], y[k]);
      spectra.input[k] += std::norm(x[k]);
      spectra.output[k] += std::norm(y[k]);
    }
  }
}

struct Band {
  std::size_t low = 0;  // first bin
  std::size_t high = 0; // last bin (inclusive)
  std::size_t bins() const { return high - low + 1; }
};

// The run of bins around the input's spectral peak where both channels carry energy (and, with
// several shots, are coherent). The output rule keeps out the bins where attenuation has left
// only noise, whose random phase would break the unwrapping. DC and the Nyquist bin are left
// out: their phase is 0 or pi whatever the delay.
std::optional<Band> select_band(const AveragedSpectra& spectra, bool use_coherence,
                                const CrossSpectrumOptions& options) {
  const std::size_t last = spectra.input.size() - 2;
  const detail::IndexRange bins{1, last + 1};
  const std::size_t peak =
      detail::first_largest(bins, [&](std::size_t k) { return spectra.input[k]; });
  // |X| >= fraction * peak  <=>  |X|^2 >= fraction^2 * peak^2, and the same for |Y|.
  const double fraction_squared = options.band_fraction * options.band_fraction;
  const double output_peak =
      detail::largest(bins, [&](std::size_t k) { return spectra.output[k]; });
  const auto usable = [&](std::size_t k) {
    return spectra.input[k] > 0.0 && spectra.input[k] >= fraction_squared * spectra.input[peak] &&
           spectra.output[k] > 0.0 && spectra.output[k] >= fraction_squared * output_peak &&
           (!use_coherence || spectra.coherence(k) >= options.min_coherence);
  };
  if (!usable(peak)) return std::nullopt;
  Band band{peak, peak};
  while (band.low > 1 && usable(band.low - 1)) --band.low;
  while (band.high < last && usable(band.high + 1)) ++band.high;
  return band;
}

struct PhaseLine {
  bool valid = false;
  double slope_rad_per_hz = 0.0;
  double intercept_rad = 0.0;
  double residual_coherence = 0.0; // |sum w exp(i residual)| / sum w
};

// Unwraps the phase of G_xy outward from the middle of the band, one wrapped step at a time, and
// fits phase = intercept + slope f by least squares weighted by |G_xy| (frequencies centred on
// their weighted mean, for conditioning).
PhaseLine fit_phase_line(const AveragedSpectra& spectra, const Band& band, double bin_hz) {
  thread_local std::vector<double> phase, weight;
  phase.assign(band.bins(), 0.0);
  weight.resize(band.bins());
  const auto step = [&](std::size_t k) { // phase(k) - phase(k - 1), wrapped to (-pi, pi]
    return std::arg(spectra.cross[k] * std::conj(spectra.cross[k - 1]));
  };
  const std::size_t middle = (band.low + band.high) / 2;
  phase[middle - band.low] = std::arg(spectra.cross[middle]);
  for (std::size_t k = middle + 1; k <= band.high; ++k)
    phase[k - band.low] = phase[k - 1 - band.low] + step(k);
  for (std::size_t k = middle; k > band.low; --k)
    phase[k - 1 - band.low] = phase[k - band.low] - step(k);

  const auto frequency = [&](std::size_t j) { return static_cast<double>(band.low + j) * bin_hz; };
  double weight_sum = 0.0, f_mean = 0.0, phase_mean = 0.0;
  for (std::size_t j = 0; j < band.bins(); ++j) {
    weight[j] = std::sqrt(std::norm(spectra.cross[band.low + j])); // |G_xy|, without hypot
    weight_sum += weight[j];
    f_mean += weight[j] * frequency(j);
    phase_mean += weight[j] * phase[j];
  }
  if (weight_sum == 0.0) return {};
  f_mean /= weight_sum;
  phase_mean /= weight_sum;
  double sff = 0.0, sfp = 0.0;
  for (std::size_t j = 0; j < band.bins(); ++j) {
    const double df = frequency(j) - f_mean;
    sff += weight[j] * df * df;
    sfp += weight[j] * df * (phase[j] - phase_mean);
  }
  PhaseLine line;
  line.valid = true;
  line.slope_rad_per_hz = sfp / sff;
  line.intercept_rad = phase_mean - line.slope_rad_per_hz * f_mean;
  Complex residuals{};
  for (std::size_t j = 0; j < band.bins(); ++j)
    residuals += weight[j] * std::polar(1.0, phase[j] - line.intercept_rad -
                                                 line.slope_rad_per_hz * frequency(j));
  line.residual_coherence = std::abs(residuals) / weight_sum;
  return line;
}

} // namespace

CrossSpectrumPick cross_spectrum_pick(std::span<const ShotSpectra> shots,
                                      const TravelTimeWindow& window,
                                      const CrossSpectrumOptions& options) {
  validate_options(options);
  validate_spectra(shots, window);
  const ShotSpectra& first = shots.front();
  CrossSpectrumPick result;
  result.pick = detail::unfound_pick(method);
  if (first.fft_size() < 8) {
    result.pick.note = "record too short for a spectral band";
    return result;
  }
  thread_local AveragedSpectra spectra;
  average_spectra(shots, spectra);
  const bool use_coherence = shots.size() > 1;
  const std::optional<Band> usable_band = select_band(spectra, use_coherence, options);
  if (!usable_band || usable_band->bins() < 3) {
    result.pick.note = "band around the input's spectral peak has fewer than 3 usable bins";
    return result;
  }
  const Band band = *usable_band;
  const double bin_hz = first.bin_hz();
  result.band_low_hz = static_cast<double>(band.low) * bin_hz;
  result.band_high_hz = static_cast<double>(band.high) * bin_hz;
  result.band_bins = band.bins();

  const PhaseLine line = fit_phase_line(spectra, band, bin_hz);
  if (!line.valid) {
    result.pick.note = "output carries no energy in the band";
    return result;
  }
  double coherence_sum = 0.0;
  for (std::size_t k = band.low; k <= band.high; ++k)
    coherence_sum += use_coherence ? spectra.coherence(k) : 1.0;
  result.mean_coherence = coherence_sum / static_cast<double>(band.bins());

  Pick& pick = result.pick;
  const double delay_s = -line.slope_rad_per_hz / (2.0 * std::numbers::pi);
  pick.note = "band " + detail::brief_number(result.band_low_hz) + " - " +
              detail::brief_number(result.band_high_hz) + " Hz (" + std::to_string(band.bins()) +
              " bins, mean coherence " + detail::brief_number(result.mean_coherence) +
              "), phase intercept " + detail::brief_number(line.intercept_rad) + " rad";
  if (delay_s < window.min_s || delay_s > window.max_s) {
    pick.note = "phase slope gives " + detail::brief_number(delay_s) +
                " s, outside the travel-time window; " + pick.note;
    return result;
  }
  pick.found = true;
  pick.travel_time_s = delay_s;
  pick.polarity = std::cos(line.intercept_rad) < 0.0 ? -1 : 1;
  pick.quality = line.residual_coherence;
  return result;
}

CrossSpectrumPick cross_spectrum_pick(const ShotSpectra& shot, const TravelTimeWindow& window,
                                      const CrossSpectrumOptions& options) {
  return cross_spectrum_pick(std::span<const ShotSpectra>(&shot, 1), window, options);
}

CrossSpectrumPick cross_spectrum_pick(std::span<const ShotView> shots,
                                      const TravelTimeWindow& window,
                                      const CrossSpectrumOptions& options) {
  validate_options(options);
  if (shots.empty()) throw std::invalid_argument(std::string(method) + ": no shot given");
  // Reused from call to call: fresh buffers per shot would cost page faults.
  thread_local std::vector<ShotSpectra> spectra;
  if (spectra.size() < shots.size()) spectra.resize(shots.size());
  for (std::size_t i = 0; i < shots.size(); ++i) {
    detail::validate_shot(method, shots[i]);
    detail::validate_window(method, shots[i], window);
    spectra[i].compute(shots[i], window);
  }
  return cross_spectrum_pick(std::span<const ShotSpectra>(spectra.data(), shots.size()), window,
                             options);
}

CrossSpectrumPick cross_spectrum_pick(const ShotView& shot, const TravelTimeWindow& window,
                                      const CrossSpectrumOptions& options) {
  return cross_spectrum_pick(std::span<const ShotView>(&shot, 1), window, options);
}

} // namespace benderlab::signal
