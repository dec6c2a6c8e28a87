// The benderlab program: a thin layer over the libraries. Exit codes: 0 success, 1 a run failed
// (message names the file, line or value at fault), 2 usage error (one line on stderr). With
// --json a failure also prints one JSON object on stdout: {"errors": [{"message", "kind", and
// "file", "line", "column" where known}]}, so a script reading stdout always gets one object.
#include "benderlab/signal/io/read_error.hpp"
#include "benderlab/version.hpp"
#include "command.hpp"
#include "json_text.hpp"

#include <CLI/CLI.hpp>
#include <gsl/gsl_errno.h>
#include <nlohmann/json.hpp>

#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <string_view>

namespace {

std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

bool json_wanted(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string_view(argv[i]) == "--json") return true;
  return false;
}

// The failure as --json prints it; `kind` is "usage" (exit 2) or "run" (exit 1).
void print_json_error(const std::exception& e, const char* kind) {
  nlohmann::ordered_json error{{"kind", kind}, {"message", one_line(e.what())}};
  if (const auto* read = dynamic_cast<const benderlab::signal::io::ReadError*>(&e)) {
    error["file"] = read->file();
    if (read->line() != 0) {
      error["line"] = read->line();
      error["column"] = read->column();
    }
  }
  std::cout << benderlab::cli::json_text(nlohmann::ordered_json{{"errors", {error}}}) << "\n";
}

} // namespace

int main(int argc, char** argv) {
  // GSL's default error handler aborts the process; the models check every status and throw.
  gsl_set_error_handler_off();
  CLI::App app{"benderlab: virtual bender-element laboratory (clay DEM, virtual bender tests, "
               "signal analysis of real scope files, G0 models)"};
  app.set_version_flag("--version", std::string("benderlab ") + benderlab::version);
  app.require_subcommand(1);
  const bool json = json_wanted(argc, argv);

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
    if (json) print_json_error(e, "usage");
    return 2;
  }

  const CLI::App* chosen = app.get_subcommands().front();
  try {
    return actions.at(chosen)();
  } catch (const benderlab::cli::UsageError& e) {
    std::cerr << "benderlab " << chosen->get_name() << ": usage error: " << one_line(e.what())
              << " (see benderlab " << chosen->get_name() << " --help)\n";
    if (json) print_json_error(e, "usage");
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "benderlab " << chosen->get_name() << ": error: " << one_line(e.what()) << "\n";
    if (json) print_json_error(e, "run");
    return 1;
  }
}
