#pragma once
// Command-line options shared by every subcommand that reads scope files: how to read them
// (overrides of the readers' guesses) and which channels are the transmitter and the receiver.
#include "benderlab/signal/io/read_options.hpp"
#include "benderlab/signal/trace.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace benderlab::cli {

struct TraceInput {
  std::string input_channel = "1";  // name, or 1-based position when no channel has that name
  std::string output_channel = "2";
  bool header = false;
  bool no_header = false;
  std::string vendor_choice;
  std::string delimiter;
  std::string decimal;
  std::optional<int> time_column;
  std::optional<double> dt_s;
  std::string time_unit;

  // Adds --vendor, --delimiter, --decimal, --header/--no-header, --time-column, --dt,
  // --time-unit, --input and --output to `app`.
  void add_options(CLI::App& app);
  // The read options with the command-line overrides applied; call after parsing.
  signal::io::ReadOptions options() const;
  // The channel names in `trace` that --input and --output designate; throws naming the
  // channel asked for and the channels present.
  std::string resolve_input(const signal::Trace& trace) const;
  std::string resolve_output(const signal::Trace& trace) const;
};

// Files named on the command line, in the order given, folders expanded to the scope files they
// hold (*.csv, *.txt, *.tsv, *.dat, any case, recursively, in natural order: s2 before s10), then
// grouped into shots (Tektronix per-channel files paired). Paths that do not exist are listed
// apart, so that a batch reports them and goes on.
struct ShotList {
  std::vector<std::vector<std::filesystem::path>> shots;
  std::vector<std::string> missing;
};
ShotList collect_shots(const std::vector<std::string>& paths);

std::string shot_name(const std::vector<std::filesystem::path>& files);

} // namespace benderlab::cli
