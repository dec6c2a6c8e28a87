#pragma once
// conj(a) * b, the product behind cross-spectra and FFT correlations, written out. std::complex's
// operator* checks every result for NaN (C99 Annex G) and falls back to a library call; on the
// finite spectra multiplied here that check's branch costs more than the arithmetic. For finite
// operands the result is bit for bit the one operator* gives.
#include <complex>

namespace benderlab::signal::detail {

inline std::complex<double> conj_times(std::complex<double> a, std::complex<double> b) {
  return {a.real() * b.real() + a.imag() * b.imag(), a.real() * b.imag() - a.imag() * b.real()};
}

} // namespace benderlab::signal::detail
