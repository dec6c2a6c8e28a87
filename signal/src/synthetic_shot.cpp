#include "benderlab/signal/synthetic_shot.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "fft_plan_cache.hpp"
#include "pick_support.hpp"

namespace benderlab::signal {

namespace {

using Complex = std::complex<double>;
constexpr double pi = std::numbers::pi;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("synthetic_shot: " + what);
}

std::string number(double v) { return detail::brief_number(v); }

void validate(const SyntheticShotOptions& o) {
  require(std::isfinite(o.dt_s) && o.dt_s > 0.0,
          "dt must be finite and > 0, got " + number(o.dt_s));
  require(std::isfinite(o.t0_s), "t0 must be finite");
  require(o.samples >= 2, "need at least 2 samples, got " + std::to_string(o.samples));
  require(o.samples <= (std::size_t{1} << 26),
          "at most 2^26 samples, got " + std::to_string(o.samples));
  const SinePulse& p = o.pulse;
  require(std::isfinite(p.frequency_hz) && p.frequency_hz > 0.0,
          "pulse frequency must be finite and > 0, got " + number(p.frequency_hz) + " Hz");
  require(p.frequency_hz < 0.5 / o.dt_s, "pulse frequency " + number(p.frequency_hz) +
                                             " Hz is not below the Nyquist frequency " +
                                             number(0.5 / o.dt_s) + " Hz");
  require(std::isfinite(p.cycles) && p.cycles > 0.0,
          "pulse cycles must be finite and > 0, got " + number(p.cycles));
  require(std::isfinite(p.amplitude_v), "pulse amplitude must be finite");
  require(std::isfinite(p.start_s), "pulse start must be finite");
  const PropagationPath& path = o.path;
  require(std::isfinite(path.travel_time_s) && path.travel_time_s >= 0.0,
          "travel time must be finite and >= 0, got " + number(path.travel_time_s) + " s");
  // The FFT path is padded by four travel times; far longer delays leave the record silent.
  const double record_s = static_cast<double>(o.samples) * o.dt_s;
  require(path.travel_time_s <= 10.0 * record_s, "travel time " + number(path.travel_time_s) +
                                                     " s exceeds 10 record lengths (" +
                                                     number(10.0 * record_s) + " s)");
  require(path.quality_factor > 0.0,
          "quality factor Q must be > 0 (infinity: no attenuation), got " +
              number(path.quality_factor));
  require(std::isfinite(path.gain), "gain must be finite");
  if (path.precursor) {
    require(std::isfinite(path.precursor->relative_amplitude) &&
                path.precursor->relative_amplitude >= 0.0,
            "precursor relative amplitude must be finite and >= 0, got " +
                number(path.precursor->relative_amplitude));
    require(path.precursor->arrival_fraction > 0.0 && path.precursor->arrival_fraction <= 1.0,
            "precursor arrival fraction must lie in (0, 1], got " +
                number(path.precursor->arrival_fraction));
  }
  require(!std::isnan(o.snr_db) && o.snr_db > -std::numeric_limits<double>::infinity(),
          "SNR must be a number of dB or +infinity (no noise)");
  if (std::isfinite(o.snr_db)) {
    const double from = p.start_s + path.travel_time_s;
    const double to = from + p.cycles / p.frequency_hz;
    const double record_end = o.t0_s + static_cast<double>(o.samples - 1) * o.dt_s;
    require(to >= o.t0_s && from <= record_end,
            "the output pulse window [" + number(from) + ", " + number(to) +
                "] s lies outside the record, so the SNR is undefined");
  }
}

double pulse_value(const SinePulse& p, double t_s) {
  const double since_start = t_s - p.start_s;
  const double duration = p.cycles / p.frequency_hz;
  if (since_start < 0.0 || since_start > duration) return 0.0;
  const double sine = p.amplitude_v * std::sin(2.0 * pi * p.frequency_hz * since_start);
  if (p.window == PulseWindow::rectangular) return sine;
  return sine * 0.5 * (1.0 - std::cos(2.0 * pi * since_start / duration));
}

// Kjartansson constant-Q response of a path with phase travel time travel_s at f0 (no gain).
Complex constant_q_response(double f_hz, double travel_s, double f0_hz, double q) {
  if (f_hz == 0.0) return 1.0;
  if (std::isinf(q)) return std::polar(1.0, -2.0 * pi * f_hz * travel_s);
  const double gamma = std::atan(1.0 / q) / pi;
  const double delay_s = travel_s * std::pow(f0_hz / f_hz, gamma);
  return std::polar(std::exp(-pi * f_hz * delay_s / q), -2.0 * pi * f_hz * delay_s);
}

Complex path_response(double f_hz, const PropagationPath& path, double f0_hz) {
  Complex h = constant_q_response(f_hz, path.travel_time_s, f0_hz, path.quality_factor);
  if (path.precursor)
    h -= path.precursor->relative_amplitude *
         constant_q_response(f_hz, path.precursor->arrival_fraction * path.travel_time_s, f0_hz,
                             path.quality_factor);
  return path.gain * h;
}

// The noise-free output: the sampled input through the path, by FFT. Padding by twice the record
// plus four travel times leaves room for the delay and the constant-Q tail, so that nothing
// wraps around into the record.
std::vector<double> propagate(const std::vector<double>& input, const SyntheticShotOptions& o) {
  const std::size_t n = input.size();
  const auto delay_samples = static_cast<std::size_t>(std::ceil(o.path.travel_time_s / o.dt_s));
  const detail::RealFft fft(detail::fft_good_size(2 * n + 4 * delay_samples));
  detail::FftwArray<double> signal;
  detail::FftwArray<Complex> spectrum;
  signal.resize(fft.size());
  spectrum.resize(fft.bins());
  detail::load_padded(input, 0.0, signal, fft.size());
  fft.forward(signal, spectrum);
  const double bin_hz = 1.0 / (static_cast<double>(fft.size()) * o.dt_s);
  const double normalise = 1.0 / static_cast<double>(fft.size());
  for (std::size_t k = 0; k < fft.bins(); ++k)
    spectrum[k] *=
        normalise * path_response(static_cast<double>(k) * bin_hz, o.path, o.pulse.frequency_hz);
  fft.inverse(spectrum, signal);
  return {signal.data(), signal.data() + n};
}

// RMS of the noise-free output over the pulse window [start + T, start + T + duration].
double pulse_window_rms(const std::vector<double>& output, const SyntheticShotOptions& o) {
  const double from = o.pulse.start_s + o.path.travel_time_s;
  const double to = from + o.pulse.cycles / o.pulse.frequency_hz;
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < output.size(); ++i) {
    const double t = o.t0_s + static_cast<double>(i) * o.dt_s;
    if (t < from || t > to) continue;
    sum += output[i] * output[i];
    ++count;
  }
  require(count > 0 && sum > 0.0, "the output pulse window [" + number(from) + ", " + number(to) +
                                      "] s holds no signal, so the SNR is undefined");
  return std::sqrt(sum / static_cast<double>(count));
}

void add_noise(std::vector<double>& output, double rms, std::uint64_t seed) {
  const std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                              &gsl_rng_free);
  if (!rng) throw std::bad_alloc();
  gsl_rng_set(rng.get(), static_cast<unsigned long>(seed));
  for (double& v : output) v += gsl_ran_gaussian(rng.get(), rms);
}

} // namespace

Trace synthetic_shot(const SyntheticShotOptions& options) {
  validate(options);
  std::vector<double> input(options.samples);
  for (std::size_t i = 0; i < input.size(); ++i)
    input[i] = pulse_value(options.pulse, options.t0_s + static_cast<double>(i) * options.dt_s);
  std::vector<double> output = propagate(input, options);
  if (std::isfinite(options.snr_db))
    add_noise(output, pulse_window_rms(output, options) / std::pow(10.0, options.snr_db / 20.0),
              options.seed);
  return Trace(options.t0_s, options.dt_s,
               {{"input", "V", std::move(input)}, {"output", "V", std::move(output)}},
               {.file = "",
                .vendor = "synthetic",
                .model = "benderlab synthetic shot",
                .trigger_time_s = options.pulse.start_s,
                .assumptions = {}});
}

} // namespace benderlab::signal
