#include "io_channel_options.hpp"

namespace benderlab::signal::io::detail {

std::optional<ChannelProblem> channel_problem(const std::vector<Channel>& channels,
                                              const ReadOptions& options) {
  const std::size_t n = channels.size();
  if (n < options.min_channels) {
    std::string names;
    for (const Channel& c : channels) names += (names.empty() ? "" : ", ") + c.name;
    return ChannelProblem{"at least " + std::to_string(options.min_channels) + " channels",
                          std::to_string(n) + " (" + names + ")"};
  }
  const auto count_problem = [&](const std::vector<std::string>& given,
                                 const char* option) -> std::optional<ChannelProblem> {
    if (given.empty() || given.size() == n) return std::nullopt;
    return ChannelProblem{"as many " + std::string(option) + " as channels (" + std::to_string(n) +
                              ")",
                          std::to_string(given.size())};
  };
  if (auto problem = count_problem(options.channel_names, "options.channel_names")) return problem;
  return count_problem(options.channel_units, "options.channel_units");
}

void apply_channel_options(std::vector<Channel>& channels, const ReadOptions& options) {
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (!options.channel_names.empty()) channels[c].name = options.channel_names[c];
    if (!options.channel_units.empty()) channels[c].unit = options.channel_units[c];
  }
}

} // namespace benderlab::signal::io::detail
