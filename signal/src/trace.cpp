#include "benderlab/signal/trace.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace benderlab::signal {

Trace::Trace(double t0_s, double dt_s, std::vector<Channel> channels, SourceInfo source)
    : t0_(t0_s), dt_(dt_s), channels_(std::move(channels)), source_(std::move(source)) {
  if (!std::isfinite(dt_) || dt_ <= 0.0)
    throw std::invalid_argument("trace: sampling interval dt must be finite and > 0, got " +
                                std::to_string(dt_));
  if (!std::isfinite(t0_))
    throw std::invalid_argument("trace: start time t0 must be finite");
  if (channels_.empty()) throw std::invalid_argument("trace: at least one channel is needed");
  const std::size_t n = channels_.front().values.size();
  for (const auto& c : channels_)
    if (c.values.size() != n)
      throw std::invalid_argument("trace: channel '" + c.name + "' has " +
                                  std::to_string(c.values.size()) + " samples, channel '" +
                                  channels_.front().name + "' has " + std::to_string(n));
}

const Channel& Trace::channel(std::size_t index) const {
  if (index >= channels_.size())
    throw std::out_of_range("trace: channel index " + std::to_string(index) +
                            " out of range (trace has " + std::to_string(channels_.size()) +
                            " channels)");
  return channels_[index];
}

const Channel& Trace::channel(std::string_view name) const {
  for (const auto& c : channels_)
    if (c.name == name) return c;
  std::string present;
  for (const auto& c : channels_) present += (present.empty() ? "" : ", ") + c.name;
  throw std::out_of_range("trace: no channel named '" + std::string(name) + "' (channels: " +
                          present + ")");
}

std::size_t Trace::samples_before(double time_s) const {
  if (!(time_s > t0_)) return 0;
  const double estimate = std::min(std::ceil((time_s - t0_) / dt_), static_cast<double>(size()));
  // The division may round either way: settle on the count that time() itself agrees with.
  auto count = static_cast<std::size_t>(estimate);
  while (count > 0 && !(time(count - 1) < time_s)) --count;
  while (count < size() && time(count) < time_s) ++count;
  return count;
}

bool Trace::has_channel(std::string_view name) const {
  for (const auto& c : channels_)
    if (c.name == name) return true;
  return false;
}

Trace Trace::with_channels(std::vector<Channel> channels) const {
  return Trace(t0_, dt_, std::move(channels), source_);
}

Trace Trace::with_time_base(double t0_s, double dt_s) const {
  return Trace(t0_s, dt_s, channels_, source_);
}

Trace Trace::select(const std::vector<std::string>& names) const {
  std::vector<Channel> picked;
  picked.reserve(names.size());
  for (const auto& n : names) picked.push_back(channel(n));
  return with_channels(std::move(picked));
}

} // namespace benderlab::signal
