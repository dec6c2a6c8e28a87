#include "fft_plan_cache.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>

namespace benderlab::signal::detail {

namespace {

bool is_5_smooth(std::size_t n) {
  for (const std::size_t p : {2U, 3U, 5U})
    while (n % p == 0) n /= p;
  return n == 1;
}

struct PlanPair {
  fftw_plan forward;
  fftw_plan inverse;
};

// One plan pair per length, created on first use under a mutex (FFTW's planner is not
// thread-safe) and destroyed only at exit, when no thread executes them any more: during the
// run a thread may be inside any plan at any time, so there is no earlier safe moment.
class PlanCache {
public:
  PlanCache() = default;
  PlanCache(const PlanCache&) = delete;
  PlanCache& operator=(const PlanCache&) = delete;
  ~PlanCache() {
    for (const auto& [n, plans] : plans_) {
      fftw_destroy_plan(plans.forward);
      fftw_destroy_plan(plans.inverse);
    }
  }

  PlanPair plans_for(std::size_t n) {
    const std::lock_guard lock(mutex_);
    if (const auto it = plans_.find(n); it != plans_.end()) return it->second;
    const int length = static_cast<int>(n);
    // FFTW_ESTIMATE plans in microseconds and never touches the arrays, so scratch arrays of the
    // right alignment are enough; FFTW_MEASURE would cost far more than it saves for one trace.
    FftwArray<double> real;
    FftwArray<std::complex<double>> complex;
    real.resize(n);
    complex.resize(n / 2 + 1);
    auto* spectrum = reinterpret_cast<fftw_complex*>(complex.data());
    const PlanPair plans{fftw_plan_dft_r2c_1d(length, real.data(), spectrum, FFTW_ESTIMATE),
                         fftw_plan_dft_c2r_1d(length, spectrum, real.data(), FFTW_ESTIMATE)};
    if (plans.forward == nullptr || plans.inverse == nullptr) {
      if (plans.forward != nullptr) fftw_destroy_plan(plans.forward);
      if (plans.inverse != nullptr) fftw_destroy_plan(plans.inverse);
      throw std::runtime_error("fft: FFTW could not plan a transform of length " +
                               std::to_string(n));
    }
    plans_.emplace(n, plans);
    return plans;
  }

private:
  std::mutex mutex_;
  std::map<std::size_t, PlanPair> plans_;
};

PlanPair plans_for(std::size_t n) {
  static PlanCache cache;
  return cache.plans_for(n);
}

} // namespace

std::size_t fft_good_size(std::size_t min_n) {
  const std::size_t step = min_n < 512 ? 1 : 128;
  std::size_t n = std::max<std::size_t>((min_n + step - 1) / step * step, 1);
  while (!is_5_smooth(n)) n += step;
  return n;
}

template <class T>
FftwArray<T>::~FftwArray() {
  fftw_free(data_);
}

template <class T>
void FftwArray<T>::resize(std::size_t n) {
  if (n <= capacity_) return;
  void* fresh = fftw_malloc(n * sizeof(T));
  if (fresh == nullptr) throw std::bad_alloc();
  fftw_free(data_);
  data_ = static_cast<T*>(fresh);
  capacity_ = n;
}

template class FftwArray<double>;
template class FftwArray<std::complex<double>>;

void load_padded(std::span<const double> from, double baseline, FftwArray<double>& to,
                 std::size_t n) {
  std::transform(from.begin(), from.end(), to.data(),
                 [baseline](double v) { return v - baseline; });
  std::fill(to.data() + from.size(), to.data() + n, 0.0);
}

RealFft::RealFft(std::size_t n) : n_(n), forward_plan_(nullptr), inverse_plan_(nullptr) {
  if (n == 0) throw std::invalid_argument("fft: transform length must be at least 1");
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::invalid_argument("fft: transform length " + std::to_string(n) + " is too large");
  const PlanPair plans = plans_for(n);
  forward_plan_ = plans.forward;
  inverse_plan_ = plans.inverse;
}

void RealFft::forward(const FftwArray<double>& samples,
                      FftwArray<std::complex<double>>& spectrum) const {
  // An out-of-place r2c transform preserves its input; FFTW's signature is just not const.
  fftw_execute_dft_r2c(forward_plan_, const_cast<double*>(samples.data()),
                       reinterpret_cast<fftw_complex*>(spectrum.data()));
}

void RealFft::inverse(FftwArray<std::complex<double>>& spectrum, FftwArray<double>& samples) const {
  fftw_execute_dft_c2r(inverse_plan_, reinterpret_cast<fftw_complex*>(spectrum.data()),
                       samples.data());
}

} // namespace benderlab::signal::detail
