#include "benderlab/signal/butterworth.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

// The steps and their order follow scipy.signal (iirfilter -> buttap, lp2*_zpk, bilinear_zpk,
// zpk2sos) so that rounding, section order and gain placement come out the same as scipy's.

namespace benderlab::signal {
namespace {

using Complex = std::complex<double>;

struct Zpk {
  std::vector<Complex> zeros;
  std::vector<Complex> poles;
  double gain;
};

std::string band_name(FilterBand band) {
  switch (band) {
  case FilterBand::lowpass: return "lowpass";
  case FilterBand::highpass: return "highpass";
  case FilterBand::bandpass: return "bandpass";
  }
  throw std::invalid_argument("butterworth: unknown filter band");
}

void require_inside_nyquist(const char* what, double frequency_hz, double sampling_rate_hz) {
  if (frequency_hz > 0.0 && frequency_hz < sampling_rate_hz / 2.0) return;
  std::ostringstream msg;
  msg << "butterworth: " << what << " = " << frequency_hz << " Hz must lie in (0, fs/2) = (0, "
      << sampling_rate_hz / 2.0 << ") Hz";
  throw std::invalid_argument(msg.str());
}

void validate(const ButterworthSpec& spec, double sampling_rate_hz) {
  if (spec.order < 1 || spec.order > 8)
    throw std::invalid_argument("butterworth: order must be 1..8, got " +
                                std::to_string(spec.order));
  if (!std::isfinite(sampling_rate_hz) || sampling_rate_hz <= 0.0) {
    std::ostringstream msg;
    msg << "butterworth: sampling rate must be finite and > 0, got " << sampling_rate_hz << " Hz";
    throw std::invalid_argument(msg.str());
  }
  const std::string band = band_name(spec.band);
  if (spec.band != FilterBand::highpass)
    require_inside_nyquist((band + " high_hz").c_str(), spec.high_hz, sampling_rate_hz);
  if (spec.band != FilterBand::lowpass)
    require_inside_nyquist((band + " low_hz").c_str(), spec.low_hz, sampling_rate_hz);
  if (spec.band == FilterBand::bandpass && spec.low_hz >= spec.high_hz) {
    std::ostringstream msg;
    msg << "butterworth: bandpass low_hz = " << spec.low_hz
        << " Hz must be below high_hz = " << spec.high_hz << " Hz";
    throw std::invalid_argument(msg.str());
  }
}

// Analog low-pass prototype with cutoff 1 rad/s: poles on the left unit half-circle (buttap).
Zpk analog_prototype(int order) {
  Zpk zpk{{}, {}, 1.0};
  for (int m = -order + 1; m < order; m += 2)
    zpk.poles.push_back(
        -std::exp(Complex(0.0, std::numbers::pi * static_cast<double>(m) / (2.0 * order))));
  return zpk;
}

// prod(from - v) over the values.
Complex product_of_differences(double from, const std::vector<Complex>& values) {
  Complex p = 1.0;
  for (const Complex& v : values) p *= from - v;
  return p;
}

// The three band transforms below take the all-pole prototype (scipy's lp2*_zpk with no finite
// zeros), so every prototype zero is at infinity.
Zpk lowpass_to_lowpass(Zpk zpk, double wo) {
  for (auto& p : zpk.poles) p *= wo;
  zpk.gain *= std::pow(wo, static_cast<double>(zpk.poles.size()));
  return zpk;
}

Zpk lowpass_to_highpass(Zpk zpk, double wo) {
  zpk.gain *= (1.0 / product_of_differences(0.0, zpk.poles)).real();
  for (auto& p : zpk.poles) p = wo / p;
  zpk.zeros.assign(zpk.poles.size(), Complex(0.0)); // the zeros at infinity move to s = 0
  return zpk;
}

Zpk lowpass_to_bandpass(Zpk zpk, double wo, double bw) {
  // Each pole splits into a pair around +wo and -wo.
  std::vector<Complex> plus, minus;
  for (const Complex& p : zpk.poles) {
    const Complex scaled = p * bw / 2.0;
    const Complex offset = std::sqrt(scaled * scaled - wo * wo);
    plus.push_back(scaled + offset);
    minus.push_back(scaled - offset);
  }
  zpk.gain *= std::pow(bw, static_cast<double>(zpk.poles.size()));
  zpk.zeros.assign(zpk.poles.size(), Complex(0.0)); // half the zeros at infinity move to s = 0
  zpk.poles = std::move(plus);
  zpk.poles.insert(zpk.poles.end(), minus.begin(), minus.end());
  return zpk;
}

// s -> z with s = 2 fs' (z - 1)/(z + 1) at scipy's normalised fs' = 2 (so 2 fs' = 4).
Zpk bilinear(Zpk zpk) {
  constexpr double fs2 = 4.0;
  const std::size_t degree = zpk.poles.size() - zpk.zeros.size(); // zeros at infinity
  zpk.gain *=
      (product_of_differences(fs2, zpk.zeros) / product_of_differences(fs2, zpk.poles)).real();
  for (auto& z : zpk.zeros) z = (fs2 + z) / (fs2 - z);
  for (auto& p : zpk.poles) p = (fs2 + p) / (fs2 - p);
  zpk.zeros.insert(zpk.zeros.end(), degree, Complex(-1.0)); // zeros at infinity go to Nyquist
  return zpk;
}

// scipy's _cplxreal for these roots: conjugate pairs exact by construction, so each pair is
// kept once (positive imaginary part), first the pairs then the real roots, each group sorted
// by real part then |imag| as scipy does. Only exact ties in the pairing distances depend on
// this order. Real roots get an exactly zero imaginary part, which marks them as real below.
std::vector<Complex> one_per_conjugate_pair(std::vector<Complex> roots) {
  const double tol = 100.0 * std::numeric_limits<double>::epsilon();
  std::stable_sort(roots.begin(), roots.end(), [](const Complex& a, const Complex& b) {
    if (a.real() != b.real()) return a.real() < b.real();
    return std::abs(a.imag()) < std::abs(b.imag());
  });
  std::vector<Complex> pairs, reals;
  for (const Complex& r : roots) {
    if (std::abs(r.imag()) <= tol * std::abs(r))
      reals.emplace_back(r.real(), 0.0);
    else if (r.imag() > 0.0)
      pairs.push_back(r);
  }
  pairs.insert(pairs.end(), reals.begin(), reals.end());
  return pairs;
}

bool is_real(const Complex& c) { return c.imag() == 0.0; }

// Index of the first root closest to the unit circle ("worst"), among those `eligible` accepts.
template <class Eligible>
std::size_t closest_to_unit_circle(const std::vector<Complex>& roots, Eligible eligible) {
  std::size_t best = roots.size();
  for (std::size_t i = 0; i < roots.size(); ++i)
    if (eligible(roots[i]) && (best == roots.size() || std::abs(1.0 - std::abs(roots[i])) <
                                                           std::abs(1.0 - std::abs(roots[best]))))
      best = i;
  return best;
}

Complex take_at(std::vector<Complex>& roots, std::size_t index) {
  if (index >= roots.size()) // cannot happen for Butterworth root sets (see below)
    throw std::logic_error("butterworth: pole-zero pairing ran out of roots");
  const Complex r = roots[index];
  roots.erase(roots.begin() + static_cast<std::ptrdiff_t>(index));
  return r;
}

Complex take_nearest(std::vector<Complex>& roots, const Complex& to) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < roots.size(); ++i)
    if (std::abs(roots[i] - to) < std::abs(roots[best] - to)) best = i;
  return take_at(roots, best);
}

// scipy's zpk2sos with pairing 'nearest', for Butterworth's root sets: all zeros are real
// (+-1, and 0 from padding) and the real poles come in an even number once an odd count is
// padded with a pole at 0, so scipy's special cases for a lone real pole or complex zeros never
// arise. Sections are filled from the last: the poles closest to the unit circle (the most
// resonant) go last, each with its nearest zeros; the gain goes into the first section.
SosFilter to_second_order_sections(Zpk zpk) {
  if (zpk.poles.size() % 2 == 1) {
    zpk.poles.emplace_back(0.0);
    zpk.zeros.emplace_back(0.0);
  }
  std::vector<Complex> poles = one_per_conjugate_pair(zpk.poles);
  std::vector<Complex> zeros = one_per_conjugate_pair(zpk.zeros);
  SosFilter sections(zpk.zeros.size() / 2);
  for (std::size_t s = sections.size(); s-- > 0;) {
    const Complex p1 =
        take_at(poles, closest_to_unit_circle(poles, [](const Complex&) { return true; }));
    const Complex p2 =
        is_real(p1) ? take_at(poles, closest_to_unit_circle(poles, is_real)) : std::conj(p1);
    const double z1 = take_nearest(zeros, p1).real();
    const double z2 = take_nearest(zeros, p1).real();
    sections[s] = {1.0, -(z1 + z2), z1 * z2, -(p1 + p2).real(), (p1 * p2).real()};
  }
  sections.front().b0 *= zpk.gain;
  sections.front().b1 *= zpk.gain;
  sections.front().b2 *= zpk.gain;
  return sections;
}

} // namespace

SosFilter design_butterworth(const ButterworthSpec& spec, double sampling_rate_hz) {
  validate(spec, sampling_rate_hz);
  // Pre-warp the cutoffs (normalised to Nyquist, as scipy's Wn) so that the bilinear transform
  // puts the -3 dB points exactly where asked.
  auto warped = [&](double frequency_hz) {
    const double wn = 2.0 * frequency_hz / sampling_rate_hz;
    return 4.0 * std::tan(std::numbers::pi * wn / 2.0);
  };
  const Zpk prototype = analog_prototype(spec.order);
  switch (spec.band) {
  case FilterBand::lowpass:
    return to_second_order_sections(bilinear(lowpass_to_lowpass(prototype, warped(spec.high_hz))));
  case FilterBand::highpass:
    return to_second_order_sections(bilinear(lowpass_to_highpass(prototype, warped(spec.low_hz))));
  case FilterBand::bandpass: {
    const double w_low = warped(spec.low_hz);
    const double w_high = warped(spec.high_hz);
    return to_second_order_sections(
        bilinear(lowpass_to_bandpass(prototype, std::sqrt(w_low * w_high), w_high - w_low)));
  }
  }
  throw std::invalid_argument("butterworth: unknown filter band");
}

} // namespace benderlab::signal
