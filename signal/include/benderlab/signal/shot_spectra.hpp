#pragma once
// Fourier transforms of a shot's two channels (pre-trigger baselines removed), zero-padded for a
// travel-time window. The cross-correlation and cross-spectrum pickers and the dominant
// frequency all start from these; computing them once per shot and handing them to each saves
// four of the seven FFTs the pickers would otherwise do on their own.
#include <complex>
#include <cstddef>
#include <memory>
#include <span>

#include "benderlab/signal/pick.hpp"

namespace benderlab::signal {

enum class ShotChannel { input, output };

// Allocation is the costly part for a stream of shots (fresh pages fault in), so one object is
// meant to be reused: compute() refills it and keeps its storage.
class ShotSpectra {
public:
  ShotSpectra(); // empty: samples() == 0; the pickers refuse it
  // Same as default construction followed by compute(shot, window).
  explicit ShotSpectra(const ShotView& shot, const TravelTimeWindow& window = {});
  ShotSpectra(ShotSpectra&&) noexcept;
  ShotSpectra& operator=(ShotSpectra&&) noexcept;
  ~ShotSpectra();

  // The transform length is the smallest FFT-friendly length >= samples + largest lag of the
  // window + 1: correlation lags up to one past the window's end then see no wrap-around, and
  // the phase step between bins, 2 pi t / (N dt), stays below pi for every admissible delay.
  // Throws std::invalid_argument for an invalid shot or window (the object is then empty).
  void compute(const ShotView& shot, const TravelTimeWindow& window = {});

  std::size_t samples() const { return samples_; } // per channel
  double dt_s() const { return dt_s_; }
  std::size_t fft_size() const { return fft_size_; }
  double bin_hz() const { return 1.0 / (static_cast<double>(fft_size_) * dt_s_); }
  // Largest lag, in samples, that correlations from these spectra may read (window end + 1).
  std::size_t max_lag() const { return fft_size_ - samples_; }
  // One-sided spectra, fft_size() / 2 + 1 bins: bin k is frequency k * bin_hz().
  std::span<const std::complex<double>> spectrum(ShotChannel channel) const;
  // Sum of squared baseline-corrected samples of a channel (unit^2).
  double energy(ShotChannel channel) const;

private:
  struct Buffers;
  std::unique_ptr<Buffers> buffers_;
  std::size_t samples_ = 0;
  double dt_s_ = 0.0;
  std::size_t fft_size_ = 0;
};

} // namespace benderlab::signal
