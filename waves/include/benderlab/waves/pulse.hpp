#pragma once
// The transmitter's motion: a sinusoidal displacement pulse of n cycles (one by default, the
// thesis' drive), optionally shaped by a Hann window so that it starts and ends smoothly. SI units.
//   u(t) = A w(t) sin(2 pi f (t - t_start))   for t_start <= t <= t_start + n / f, else 0
//   w = 1 (no window) or sin^2(pi (t - t_start) f / n) (Hann)

namespace benderlab::waves {

enum class PulseWindow { none, hann };

struct Pulse {
  double frequency_hz = 0.0;
  double amplitude_m = 0.0;
  int cycles = 1;
  PulseWindow window = PulseWindow::none;
  double start_s = 0.0;
};

// Throws std::invalid_argument naming the setting when the frequency or amplitude is not finite
// and positive, cycles < 1, or the start is negative or not finite.
void validate(const Pulse& pulse);

double pulse_duration_s(const Pulse& pulse); // n / f
double pulse_displacement_m(const Pulse& pulse, double time_s);

} // namespace benderlab::waves
