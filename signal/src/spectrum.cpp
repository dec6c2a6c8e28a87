#include "benderlab/signal/spectrum.hpp"

#include <cmath>
#include <complex>
#include <numeric>
#include <stdexcept>

#include "fft_plan_cache.hpp"
#include "peak_search.hpp"
#include "pick_support.hpp"

namespace benderlab::signal {

namespace {

DominantFrequency spectral_peak(std::span<const std::complex<double>> spectrum, double bin_hz,
                                double dt_s) {
  // The peak is searched on |X|^2 (no square root per bin); only the three bins the parabola
  // needs are turned into amplitudes.
  const std::size_t peak = detail::first_largest(
      {1, spectrum.size()}, [spectrum](std::size_t k) { return std::norm(spectrum[k]); });
  DominantFrequency result;
  if (std::norm(spectrum[peak]) == 0.0) {
    result.note = "channel is constant: no spectral peak";
    return result;
  }
  const auto amplitude = [&](std::size_t k) { return std::sqrt(std::norm(spectrum[k])); };
  // The last bin has no right neighbour: it stays unrefined.
  const detail::Vertex vertex =
      peak + 1 < spectrum.size()
          ? detail::parabolic_vertex(amplitude(peak - 1), amplitude(peak), amplitude(peak + 1))
          : detail::Vertex{0.0, amplitude(peak)};
  result.found = true;
  result.frequency_hz = (static_cast<double>(peak) + vertex.offset) * bin_hz;
  result.spectral_amplitude = dt_s * vertex.value;
  result.note = "peak bin " + std::to_string(peak) + " of " + std::to_string(spectrum.size()) +
                ", bin spacing " + detail::brief_number(bin_hz) + " Hz";
  return result;
}

} // namespace

DominantFrequency dominant_frequency(std::span<const double> samples, double dt_s) {
  constexpr const char* method = "dominant_frequency";
  if (samples.size() < 3)
    throw std::invalid_argument(std::string(method) + ": need at least 3 samples, got " +
                                std::to_string(samples.size()));
  if (!std::isfinite(dt_s) || dt_s <= 0.0)
    throw std::invalid_argument(std::string(method) +
                                ": sampling interval dt must be finite and > 0, got " +
                                detail::brief_number(dt_s));
  detail::require_finite_samples(method, "channel", samples);

  const detail::RealFft fft(detail::fft_good_size(samples.size()));
  thread_local detail::FftwArray<double> padded;
  thread_local detail::FftwArray<std::complex<double>> spectrum;
  padded.resize(fft.size());
  spectrum.resize(fft.bins());
  // The mean would otherwise leak from DC into the low bins through the zero padding.
  const double mean =
      std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(samples.size());
  detail::load_padded(samples, mean, padded, fft.size());
  fft.forward(padded, spectrum);
  return spectral_peak({spectrum.data(), fft.bins()},
                       1.0 / (static_cast<double>(fft.size()) * dt_s), dt_s);
}

DominantFrequency dominant_frequency(const ShotSpectra& spectra, ShotChannel channel) {
  detail::require_spectra("dominant_frequency", spectra);
  return spectral_peak(spectra.spectrum(channel), spectra.bin_hz(), spectra.dt_s());
}

} // namespace benderlab::signal
