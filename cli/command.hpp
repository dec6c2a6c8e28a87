#pragma once
// One subcommand of the benderlab program. Each lives in its own file (cli/<name>_command.cpp)
// and is listed once, in command_registry.cpp.
#include <CLI/CLI.hpp>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace benderlab::cli {

// Attaches the subcommand's options to `sub` and returns the action to run once parsing has
// succeeded. The action returns the exit code (0 ok, 1 run failure); it may also throw, and
// main() turns the exception into a one-line message and exit code 1.
using Action = std::function<int()>;

// Thrown by an action for arguments that parse but make no sense together (an empty window, a
// band-pass with low >= high): main() reports it like a parse error, one line and exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Command {
  std::string name;
  std::string summary;
  std::function<Action(CLI::App& sub)> attach;
};

const std::vector<Command>& all_commands();

} // namespace benderlab::cli
