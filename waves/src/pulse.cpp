#include "benderlab/waves/pulse.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace benderlab::waves {

void validate(const Pulse& pulse) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(pulse.frequency_hz))
    throw std::invalid_argument("pulse frequency must be finite and > 0 Hz, got " + std::to_string(pulse.frequency_hz));
  if (!positive(pulse.amplitude_m))
    throw std::invalid_argument("pulse amplitude must be finite and > 0 m, got " + std::to_string(pulse.amplitude_m));
  if (pulse.cycles < 1) throw std::invalid_argument("pulse cycles must be >= 1, got " + std::to_string(pulse.cycles));
  if (!std::isfinite(pulse.start_s) || pulse.start_s < 0.0)
    throw std::invalid_argument("pulse start must be finite and >= 0 s, got " + std::to_string(pulse.start_s));
}

double pulse_duration_s(const Pulse& pulse) { return pulse.cycles / pulse.frequency_hz; }

double pulse_displacement_m(const Pulse& pulse, double time_s) {
  const double t = time_s - pulse.start_s;
  if (t <= 0.0 || t >= pulse_duration_s(pulse)) return 0.0;
  const double phase = 2.0 * std::numbers::pi * pulse.frequency_hz * t;
  double window = 1.0;
  if (pulse.window == PulseWindow::hann) {
    const double s = std::sin(phase / (2.0 * pulse.cycles));
    window = s * s;
  }
  return pulse.amplitude_m * window * std::sin(phase);
}

} // namespace benderlab::waves
