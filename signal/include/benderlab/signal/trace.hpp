#pragma once
// A recorded signal on a uniform time base: what a scope file holds and what a virtual bender
// test produces. Everything downstream (filters, pickers, Vs/G0) takes a Trace, so it cannot tell
// a real shot from a virtual one. Times are in seconds; channel values keep their own unit.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace benderlab::signal {

struct Channel {
  std::string name;           // e.g. "CH1", "input", "receiver_top"
  std::string unit;           // e.g. "V", "mV", "m", "N"
  std::vector<double> values; // one value per sample, in `unit`
};

// Where a trace came from; empty strings when unknown.
struct SourceInfo {
  std::string file;
  std::string vendor;                   // "tektronix", "keysight", ..., "virtual", "synthetic"
  std::string model;                    // instrument model as written in the file
  std::optional<double> trigger_time_s; // trigger instant on the trace's time axis, when known
  // What the reader had to guess because the file does not say it, as machine-readable flags
  // (e.g. "time_unit_assumed_s"); every analysis of the trace carries them into its flags.
  std::vector<std::string> assumptions;
};

class Trace {
public:
  // Throws std::invalid_argument when dt is not finite and positive, t0 is not finite,
  // there is no channel, or the channels differ in length.
  Trace(double t0_s, double dt_s, std::vector<Channel> channels, SourceInfo source = {});

  double t0() const { return t0_; }
  double dt() const { return dt_; }
  double sampling_rate_hz() const { return 1.0 / dt_; }
  std::size_t size() const { return channels_.front().values.size(); }
  double time(std::size_t i) const { return t0_ + static_cast<double>(i) * dt_; }
  double duration() const { return static_cast<double>(size()) * dt_; }
  // How many samples lie strictly before time_s (0 for NaN): the pre-trigger record of a trigger
  // at time_s. Exact for any time, also one that falls on a sample.
  std::size_t samples_before(double time_s) const;

  const std::vector<Channel>& channels() const { return channels_; }
  const Channel& channel(std::size_t index) const;
  // Throws std::out_of_range naming the channel asked for and the ones present.
  const Channel& channel(std::string_view name) const;
  bool has_channel(std::string_view name) const;
  const SourceInfo& source() const { return source_; }

  // Operations return new traces; the original is never changed.
  Trace with_channels(std::vector<Channel> channels) const;
  Trace with_time_base(double t0_s, double dt_s) const;
  Trace select(const std::vector<std::string>& names) const;

private:
  double t0_;
  double dt_;
  std::vector<Channel> channels_;
  SourceInfo source_;
};

} // namespace benderlab::signal
