#pragma once
// Runs the built benderlab program through the shell and captures what a user would see.
#include <filesystem>
#include <string>

struct CliResult {
  int exit_code;
  std::string out; // stdout
  std::string err; // stderr
};

// `arguments` are appended to the program path as written (shell syntax).
CliResult run_cli(const std::string& arguments);

// A path as one shell word.
inline std::string in_quotes(const std::filesystem::path& p) { return "'" + p.string() + "'"; }
