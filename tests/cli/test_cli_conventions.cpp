// The command-line conventions every subcommand shares (issue "Foundation").
#include <catch2/catch.hpp>

#include "run_cli.hpp"
#include "scratch_folder.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

namespace {
long count_lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }
} // namespace

TEST_CASE("the version flag prints the project version and exits 0", "[cli]") {
  const CliResult r = run_cli("--version");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find(BENDERLAB_VERSION) != std::string::npos);
}

TEST_CASE("the help flag lists every registered subcommand", "[cli]") {
  const CliResult r = run_cli("--help");
  CHECK(r.exit_code == 0);
  for (const char* sub : {"run", "analyse", "filter", "inspect", "unsat", "dem", "compress", "bender", "wave-error"}) CHECK(r.out.find(sub) != std::string::npos);
}

TEST_CASE("a usage error is one line on stderr and exit code 2", "[cli]") {
  for (const char* args : {"", "--no-such-option", "no-such-command", "run --no-such-flag"}) {
    INFO("arguments: " << args);
    const CliResult r = run_cli(args);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(count_lines(r.err) == 1);
  }
}

TEST_CASE("run --json prints exactly one JSON object on stdout", "[cli]") {
  const ScratchFolder scratch("run_json");
  const CliResult r = run_cli("run --scene square-lattice --json --output '" + scratch.path().string() + "'");
  REQUIRE(r.exit_code == 0);
  const auto doc = nlohmann::json::parse(r.out); // throws on anything but one JSON document
  CHECK(doc.is_object());
}

TEST_CASE("a failure with --json still prints one JSON object, with the file and position", "[cli]") {
  const ScratchFolder scratch("json_errors");
  const auto bad = scratch.path() / "bad.csv";
  {
    std::ofstream f(bad);
    f << "time_s,a\n0,1\n1,x\n";
  }
  const CliResult run = run_cli("inspect --json " + in_quotes(bad));
  CHECK(run.exit_code == 1);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc.at("errors").size() == 1);
  const auto& error = doc["errors"][0];
  CHECK(error.at("kind") == "run");
  CHECK(error.at("file") == bad.string());
  CHECK(error.at("line") == 3);
  CHECK(error.at("column") == 3);

  const CliResult usage = run_cli("inspect --json --no-such-option " + in_quotes(bad));
  CHECK(usage.exit_code == 2);
  CHECK(nlohmann::json::parse(usage.out).at("errors").at(0).at("kind") == "usage");
}

TEST_CASE("run refuses options its scene would ignore, and absurd test settings, before any work", "[cli]") {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"run --scene hexagonal-lattice --cycles 3", "--cycles applies to the clay scene only"},
      {"run --scene square-lattice --seed 2", "--seed applies to the clay scene only"},
      {"run --lattice-rows 64", "--lattice-rows applies to the lattice scenes only"},
      {"run --strain nan", "must be a finite number"},
      {"run --strain 0.1", "a strain in percent? give the ratio"},
      {"run --scene square-lattice --lattice-rows 10", "--lattice-rows"}};
  for (const auto& [args, message] : cases) {
    INFO(args);
    const CliResult r = run_cli(args);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(message));
  }
}
