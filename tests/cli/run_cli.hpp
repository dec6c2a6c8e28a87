#pragma once
// Runs the built benderlab program through the shell and captures what a user would see.
#include <string>

struct CliResult {
  int exit_code;
  std::string out; // stdout
  std::string err; // stderr
};

// `arguments` are appended to the program path as written (shell syntax).
CliResult run_cli(const std::string& arguments);
