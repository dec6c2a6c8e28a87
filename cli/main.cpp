// The benderlab program: a thin layer over the libraries. Exit codes: 0 success, 1 a run failed
// (message names the file, line or value at fault), 2 usage error (one line on stderr).
#include "benderlab/version.hpp"
#include "command.hpp"

#include <CLI/CLI.hpp>
#include <gsl/gsl_errno.h>

#include <exception>
#include <iostream>
#include <map>
#include <string>

namespace {

std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

} // namespace

int main(int argc, char** argv) {
  // GSL's default error handler aborts the process; the models check every status and throw.
  gsl_set_error_handler_off();
  CLI::App app{"benderlab: virtual bender-element laboratory (clay DEM, virtual bender tests, "
               "signal analysis of real scope files, G0 models)"};
  app.set_version_flag("--version", std::string("benderlab ") + benderlab::version);
  app.require_subcommand(1);

  std::map<const CLI::App*, benderlab::cli::Action> actions;
  for (const auto& command : benderlab::cli::all_commands()) {
    CLI::App* sub = app.add_subcommand(command.name, command.summary);
    actions[sub] = command.attach(*sub);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "benderlab: usage error: " << one_line(e.what()) << " (see benderlab --help)\n";
    return 2;
  }

  const CLI::App* chosen = app.get_subcommands().front();
  try {
    return actions.at(chosen)();
  } catch (const benderlab::cli::UsageError& e) {
    std::cerr << "benderlab " << chosen->get_name() << ": usage error: " << one_line(e.what())
              << " (see benderlab " << chosen->get_name() << " --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "benderlab " << chosen->get_name() << ": error: " << one_line(e.what()) << "\n";
    return 1;
  }
}
