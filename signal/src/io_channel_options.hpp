#pragma once
// The channel-related ReadOptions (min_channels, channel_names, channel_units), shared by the
// single-file reader and the shot reader, which report problems at different places.
#include "benderlab/signal/io/read_options.hpp"
#include "benderlab/signal/trace.hpp"

#include <optional>
#include <string>
#include <vector>

namespace benderlab::signal::io::detail {

struct ChannelProblem {
  std::string expected;
  std::string found;
};

// Too few channels for options.min_channels, or names/units lists of the wrong length.
std::optional<ChannelProblem> channel_problem(const std::vector<Channel>& channels,
                                              const ReadOptions& options);

// Renames and re-units the channels as the options say (lengths checked by channel_problem).
void apply_channel_options(std::vector<Channel>& channels, const ReadOptions& options);

} // namespace benderlab::signal::io::detail
