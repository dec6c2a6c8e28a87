#include "run_cli.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

CliResult run_cli(const std::string& arguments) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("benderlab-cli-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto out = dir / "stdout", err = dir / "stderr";
  const std::string command = std::string("'") + BENDERLAB_CLI + "' " + arguments + " >'" +
                              out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status)) throw std::runtime_error("could not run: " + command);
  CliResult r{WEXITSTATUS(status), slurp(out), slurp(err)};
  std::filesystem::remove_all(dir);
  return r;
}
