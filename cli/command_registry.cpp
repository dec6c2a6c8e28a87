// The one place where subcommands are registered; later issues add theirs here.
#include "command.hpp"

namespace benderlab::cli {

Command run_command();

const std::vector<Command>& all_commands() {
  static const std::vector<Command> commands = {
      run_command(),
  };
  return commands;
}

} // namespace benderlab::cli
