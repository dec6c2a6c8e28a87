#pragma once
// Real-to-complex FFTs of any length, with plans made once per length and shared by every thread.
// Private to the signal library (public headers must not expose FFTW).
//
// Thread safety: FFTW's planner is not thread-safe, its execute functions are. Plans are created
// under one mutex and destroyed only at exit (one pair per distinct length, and lengths are
// rounded up by fft_good_size, so the cache stays small); transforms run on the caller's
// FftwArray buffers through the new-array interface, so threads never share data. Code elsewhere
// in benderlab that plans FFTW transforms must go through this cache too, or the planner could
// race.
#include <fftw3.h>

#include <complex>
#include <cstddef>
#include <span>

namespace benderlab::signal::detail {

// Smallest n >= min_n whose only prime factors are 2, 3 and 5 and, from min_n = 512 on, that is
// a multiple of 128: FFTW_ESTIMATE plans are fastest there. Timed on every 5-smooth length from
// 400 to 70,000 (r2c + c2r), this takes 11-20 % less time on average than the next 5-smooth
// length and at worst 14 % more; 20,480 instead of 20,000 (a 10,000-sample shot's spectra)
// takes 25 % less. (Factors of 7 are left out: with FFTW_ESTIMATE some such lengths, e.g. 13125,
// ran 3x slower per n log n.)
std::size_t fft_good_size(std::size_t min_n);

// A buffer from fftw_malloc, so every buffer has the SIMD alignment the cached plans assume.
// resize() keeps the storage when it is already large enough (no allocation in steady state)
// and leaves the contents unspecified.
template <class T>
class FftwArray {
public:
  FftwArray() = default;
  FftwArray(const FftwArray&) = delete;
  FftwArray& operator=(const FftwArray&) = delete;
  ~FftwArray();
  void resize(std::size_t n);
  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

private:
  T* data_ = nullptr;
  std::size_t capacity_ = 0;
};

extern template class FftwArray<double>;
extern template class FftwArray<std::complex<double>>;

// Writes `from - baseline` to to[0, from.size()) and zeros to to[from.size(), n): the zero padding
// that turns the FFT's circular products into linear ones. `to` must hold n >= from.size().
void load_padded(std::span<const double> from, double baseline, FftwArray<double>& to,
                 std::size_t n);

// Forward r2c and inverse c2r transforms of length n (n/2 + 1 complex bins).
class RealFft {
public:
  explicit RealFft(std::size_t n); // throws std::invalid_argument for n == 0
  std::size_t size() const { return n_; }
  std::size_t bins() const { return n_ / 2 + 1; }
  // samples[0, n) -> spectrum[0, n/2]; samples are left unchanged.
  void forward(const FftwArray<double>& samples, FftwArray<std::complex<double>>& spectrum) const;
  // spectrum[0, n/2] -> samples[0, n), NOT normalised: the result is n times the inverse DFT.
  // The spectrum is overwritten (FFTW's c2r works in place on its input).
  void inverse(FftwArray<std::complex<double>>& spectrum, FftwArray<double>& samples) const;

private:
  std::size_t n_;
  fftw_plan forward_plan_;
  fftw_plan inverse_plan_;
};

} // namespace benderlab::signal::detail
