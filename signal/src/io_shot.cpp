// Tektronix TDS/TBS scopes write one file per channel; a shot is put back together here.
#include "benderlab/signal/io/shot.hpp"

#include "benderlab/signal/io/read_error.hpp"
#include "benderlab/signal/io/scope_reader.hpp"
#include "io_channel_options.hpp"
#include "io_number.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <regex>
#include <stdexcept>
#include <utility>

namespace benderlab::signal::io {

namespace fs = std::filesystem;

namespace {

// "F0002CH1.CSV" -> {"F0002", 1}, any case. A prefix someone added when copying the files
// ("shot3_F0002CH1.CSV") stays part of the shot's name, so renamed copies still pair.
std::optional<std::pair<std::string, int>> tektronix_channel_file(const fs::path& file) {
  static const std::regex pattern(R"((.*F\d+)CH(\d{1,3})\.CSV)", std::regex::icase);
  const std::string name = file.filename().string();
  std::smatch match;
  if (!std::regex_match(name, match, pattern)) return std::nullopt;
  std::string shot = match[1].str();
  for (char& c : shot) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return std::make_pair(std::move(shot), std::stoi(match[2].str()));
}

void check_same_time_base(const Trace& first, const Trace& other, const std::string& first_file,
                          const std::string& other_file) {
  using detail::format_number;
  if (other.size() != first.size())
    throw ReadError(other_file, std::to_string(first.size()) + " samples like " + first_file,
                    std::to_string(other.size()));
  if (std::abs(other.dt() - first.dt()) > 1e-9 * first.dt())
    throw ReadError(other_file,
                    "a sample interval of " + format_number(first.dt()) + " s like " + first_file,
                    format_number(other.dt()) + " s");
  if (std::abs(other.t0() - first.t0()) > 0.5 * first.dt())
    throw ReadError(other_file,
                    "a start time of " + format_number(first.t0()) + " s like " + first_file,
                    format_number(other.t0()) + " s");
}

} // namespace

std::vector<std::vector<fs::path>> group_shots(std::vector<fs::path> files) {
  // Shots keep the order in which their first file was given: the caller's order is the
  // order of the stress steps, and only the caller knows it.
  std::vector<std::vector<std::pair<int, fs::path>>> shots;
  std::map<std::pair<fs::path, std::string>, std::size_t> tektronix_shot_index;
  for (fs::path& file : files) {
    const auto tek = tektronix_channel_file(file);
    if (!tek) {
      shots.push_back({{0, std::move(file)}});
      continue;
    }
    const auto [it, is_new] = tektronix_shot_index.try_emplace({file.parent_path(), tek->first}, shots.size());
    if (is_new) shots.emplace_back();
    shots[it->second].emplace_back(tek->second, std::move(file));
  }
  std::vector<std::vector<fs::path>> grouped;
  grouped.reserve(shots.size());
  for (auto& channel_files : shots) {
    std::sort(channel_files.begin(), channel_files.end()); // CH1, CH2, ... within a shot
    std::vector<fs::path> paths;
    for (auto& [channel, path] : channel_files) paths.push_back(std::move(path));
    grouped.push_back(std::move(paths));
  }
  return grouped;
}

Trace read_shot(const std::vector<fs::path>& files, const ReadOptions& options) {
  if (files.empty()) throw std::invalid_argument("read_shot: a shot needs at least one file");
  if (files.size() == 1) return read_scope_file(files.front(), options);

  // Channel options describe the merged shot, not each file.
  ReadOptions per_file = options;
  per_file.min_channels = 1;
  per_file.channel_names.clear();
  per_file.channel_units.clear();
  const Trace first = read_scope_file(files.front(), per_file);
  const std::string first_file = files.front().string();
  std::vector<Channel> channels = first.channels();
  for (std::size_t f = 1; f < files.size(); ++f) {
    const Trace other = read_scope_file(files[f], per_file);
    check_same_time_base(first, other, first_file, files[f].string());
    for (const Channel& channel : other.channels()) {
      const bool taken = std::any_of(channels.begin(), channels.end(),
                                     [&](const Channel& c) { return c.name == channel.name; });
      if (taken)
        throw ReadError(files[f].string(), "a channel not already in the shot",
                        "'" + channel.name + "' again");
      channels.push_back(channel);
    }
  }
  if (const auto problem = detail::channel_problem(channels, options))
    throw ReadError(first_file, problem->expected + " in the shot", problem->found);
  detail::apply_channel_options(channels, options);
  return Trace(first.t0(), first.dt(), std::move(channels), first.source());
}

} // namespace benderlab::signal::io
