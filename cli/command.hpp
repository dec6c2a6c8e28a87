#pragma once
// One subcommand of the benderlab program. Each lives in its own file (cli/<name>_command.cpp)
// and is listed once, in command_registry.cpp.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace benderlab::cli {

// Attaches the subcommand's options to `sub` and returns the action to run once parsing has
// succeeded. The action returns the exit code (0 ok, 1 run failure); it may also throw, and
// main() turns the exception into a one-line message and exit code 1.
using Action = std::function<int()>;

struct Command {
  std::string name;
  std::string summary;
  std::function<Action(CLI::App& sub)> attach;
};

const std::vector<Command>& all_commands();

} // namespace benderlab::cli
