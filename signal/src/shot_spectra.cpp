#include "benderlab/signal/shot_spectra.hpp"

#include <algorithm>
#include <numeric>

#include "fft_plan_cache.hpp"
#include "pick_support.hpp"

namespace benderlab::signal {

struct ShotSpectra::Buffers {
  detail::FftwArray<std::complex<double>> input, output;
  double input_energy = 0.0, output_energy = 0.0;
};

namespace {

// Transforms `channel - baseline`, zero-padded to the transform length, into `spectrum`, and
// returns the corrected channel's energy.
double transform(std::span<const double> channel, double baseline, const detail::RealFft& fft,
                 detail::FftwArray<std::complex<double>>& spectrum) {
  thread_local detail::FftwArray<double> padded;
  padded.resize(fft.size());
  detail::load_padded(channel, baseline, padded, fft.size());
  spectrum.resize(fft.bins());
  fft.forward(padded, spectrum);
  return std::inner_product(padded.data(), padded.data() + channel.size(), padded.data(), 0.0);
}

} // namespace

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
  buffers_->input_energy =
      transform(shot.input, detail::pretrigger_baseline(shot.input, shot), fft, buffers_->input);
  buffers_->output_energy =
      transform(shot.output, detail::pretrigger_baseline(shot.output, shot), fft, buffers_->output);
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
