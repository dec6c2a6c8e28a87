#include "benderlab/signal/stacking.hpp"

#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace benderlab::signal {
namespace {

[[noreturn]] void mismatch(std::size_t shot, const std::string& what) {
  throw std::invalid_argument("stack: shot " + std::to_string(shot) +
                              " does not match shot 0: " + what);
}

void require_same_layout(const Trace& first, const Trace& shot, std::size_t index) {
  if (std::abs(shot.dt() - first.dt()) > 1e-9 * first.dt() ||
      std::abs(shot.t0() - first.t0()) > 0.01 * first.dt()) {
    std::ostringstream msg;
    msg.precision(12);
    msg << "time base t0 = " << shot.t0() << " s, dt = " << shot.dt()
        << " s instead of t0 = " << first.t0() << " s, dt = " << first.dt() << " s";
    mismatch(index, msg.str());
  }
  if (shot.size() != first.size())
    mismatch(index,
             std::to_string(shot.size()) + " samples instead of " + std::to_string(first.size()));
  if (shot.channels().size() != first.channels().size())
    mismatch(index, std::to_string(shot.channels().size()) + " channels instead of " +
                        std::to_string(first.channels().size()));
  for (std::size_t c = 0; c < first.channels().size(); ++c) {
    const Channel& expected = first.channel(c);
    const Channel& got = shot.channel(c);
    if (got.name != expected.name || got.unit != expected.unit)
      mismatch(index, "channel " + std::to_string(c) + " is '" + got.name + "' [" + got.unit +
                          "] instead of '" + expected.name + "' [" + expected.unit + "]");
  }
}

} // namespace

Trace stack(std::span<const Trace> shots) {
  if (shots.empty()) throw std::invalid_argument("stack: no shots to stack");
  const Trace& first = shots.front();
  for (std::size_t k = 1; k < shots.size(); ++k) require_same_layout(first, shots[k], k);
  std::vector<Channel> mean = first.channels();
  // Running mean: mean_k = mean_(k-1) + (x_k - mean_(k-1)) / k, which keeps identical shots
  // exactly unchanged and needs no sum that grows with the number of shots.
  for (std::size_t k = 1; k < shots.size(); ++k) {
    const double count = static_cast<double>(k + 1);
    for (std::size_t c = 0; c < mean.size(); ++c) {
      std::vector<double>& m = mean[c].values;
      const std::vector<double>& x = shots[k].channel(c).values;
      for (std::size_t i = 0; i < m.size(); ++i) m[i] += (x[i] - m[i]) / count;
    }
  }
  return first.with_channels(std::move(mean));
}

} // namespace benderlab::signal
