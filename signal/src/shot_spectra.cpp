#include "benderlab/signal/shot_spectra.hpp"

#include <algorithm>

#include "fft_plan_cache.hpp"
#include "pick_support.hpp"

namespace benderlab::signal {

namespace {

// One channel, baseline-corrected and zero-padded, as the real FFT reads it.
struct PaddedChannel {
  detail::FftwArray<double> values;
  // values[zero_begin, zero_end) is known to hold zeros (the real FFT leaves its input alone),
  // so padding the next channel or the next shot of the same size writes no zeros again.
  std::size_t zero_begin = 0, zero_end = 0;
};

// Writes `channel - baseline`, zero-padded to n, to b and returns the corrected channel's energy.
// The energy is summed in four interleaved partial sums: one running sum is a chain of dependent
// adds that takes longer than the rest of the copy.
double load_padded(std::span<const double> channel, double baseline, PaddedChannel& b,
                   std::size_t n) {
  const double* const before = b.values.data();
  b.values.resize(n);
  if (b.values.data() != before) b.zero_begin = b.zero_end = 0; // fresh storage
  double energy[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t j = 0;
  for (; j + 4 <= channel.size(); j += 4)
    for (std::size_t lane = 0; lane < 4; ++lane) {
      const double v = channel[j + lane] - baseline;
      b.values[j + lane] = v;
      energy[lane] += v * v;
    }
  for (; j < channel.size(); ++j) {
    const double v = channel[j] - baseline;
    b.values[j] = v;
    energy[0] += v * v;
  }
  // Zeros are needed on [samples, n); only the part outside the known-zero run is written.
  const std::size_t samples = channel.size();
  const std::size_t known_begin = std::max(samples, b.zero_begin);
  const std::size_t known_end = std::min(n, b.zero_end);
  double* const data = b.values.data();
  if (known_begin < known_end) {
    std::fill(data + samples, data + known_begin, 0.0);
    std::fill(data + known_end, data + n, 0.0);
  } else {
    std::fill(data + samples, data + n, 0.0);
  }
  b.zero_begin = samples;
  b.zero_end = n;
  return (energy[0] + energy[1]) + (energy[2] + energy[3]);
}

// Transforms `channel - baseline`, zero-padded to the transform length, into `spectrum`, and
// returns the corrected channel's energy.
double transform(std::span<const double> channel, double baseline, const detail::RealFft& fft,
                 PaddedChannel& padded, detail::FftwArray<std::complex<double>>& spectrum) {
  const double energy = load_padded(channel, baseline, padded, fft.size());
  spectrum.resize(fft.bins());
  fft.forward(padded.values, spectrum);
  return energy;
}

} // namespace

struct ShotSpectra::Buffers {
  PaddedChannel padded; // shared by the two channels, one after the other
  detail::FftwArray<std::complex<double>> input, output;
  double input_energy = 0.0, output_energy = 0.0;
};

ShotSpectra::ShotSpectra() : buffers_(std::make_unique<Buffers>()) {}

ShotSpectra::ShotSpectra(const ShotView& shot, const TravelTimeWindow& window) : ShotSpectra() {
  compute(shot, window);
}

void ShotSpectra::compute(const ShotView& shot, const TravelTimeWindow& window) {
  constexpr const char* method = "shot_spectra";
  // Empty until the new spectra are complete, so a throw leaves no stale half.
  samples_ = 0;
  fft_size_ = 0;
  dt_s_ = 0.0;
  detail::validate_shot(method, shot);
  detail::validate_window(method, shot, window);
  if (!buffers_) buffers_ = std::make_unique<Buffers>(); // after a move
  const std::size_t samples = shot.input.size();
  const detail::IndexRange lags = detail::lag_range(samples, shot.dt_s, window);
  const detail::RealFft fft(detail::fft_good_size(samples + std::max<std::size_t>(lags.end, 1)));
  Buffers& b = *buffers_;
  const double input_baseline = detail::pretrigger_baseline(shot.input, shot);
  const double output_baseline = detail::pretrigger_baseline(shot.output, shot);
  b.input_energy = transform(shot.input, input_baseline, fft, b.padded, b.input);
  b.output_energy = transform(shot.output, output_baseline, fft, b.padded, b.output);
  samples_ = samples;
  dt_s_ = shot.dt_s;
  fft_size_ = fft.size();
}

ShotSpectra::ShotSpectra(ShotSpectra&&) noexcept = default;
ShotSpectra& ShotSpectra::operator=(ShotSpectra&&) noexcept = default;
ShotSpectra::~ShotSpectra() = default;

std::span<const std::complex<double>> ShotSpectra::spectrum(ShotChannel channel) const {
  if (samples_ == 0) return {};
  const auto& bins = channel == ShotChannel::input ? buffers_->input : buffers_->output;
  return {bins.data(), fft_size_ / 2 + 1};
}

double ShotSpectra::energy(ShotChannel channel) const {
  if (samples_ == 0) return 0.0;
  return channel == ShotChannel::input ? buffers_->input_energy : buffers_->output_energy;
}

} // namespace benderlab::signal
