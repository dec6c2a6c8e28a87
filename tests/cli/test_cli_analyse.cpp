// benderlab analyse / inspect / filter on files written for the test, with known answers.
#include <catch2/catch.hpp>

#include "run_cli.hpp"
#include "scratch_folder.hpp"

#include "benderlab/signal/io/trace_csv_writer.hpp"
#include "benderlab/signal/synthetic_shot.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

using benderlab::signal::SyntheticShotOptions;

namespace {

// A shot of 0.1 m at Vs = 200 m/s (0.5 ms), 5 kHz, written as the generic CSV the tool exports.
void write_shot(const std::filesystem::path& file, double travel_time_s = 0.5e-3) {
  SyntheticShotOptions o;
  o.path.travel_time_s = travel_time_s;
  o.samples = 3000;
  o.t0_s = -0.5e-3;
  o.snr_db = 40.0;
  benderlab::signal::io::write_trace_csv(benderlab::signal::synthetic_shot(o), file);
}


} // namespace

TEST_CASE("inspect --json shows what the reader understood", "[cli]") {
  ScratchFolder dir("inspect");
  {
    std::ofstream f(dir / "scope.csv");
    f << "time (s),CH1 (V),CH2 (mV)\n-0.001,0.5,12\n-0.0009,0.25,13\n-0.0008,-0.125,14\n";
  }
  const CliResult r = run_cli("inspect --json " + in_quotes(dir / "scope.csv"));
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["n"] == 3);
  CHECK(j["dt"].get<double>() == Approx(1e-4));
  CHECK(j["t0"].get<double>() == Approx(-1e-3));
  REQUIRE(j["channels"].size() == 2);
  CHECK(j["channels"][1]["unit"] == "mV");
  CHECK(j["channels"][0]["first"].get<double>() == 0.5);
  CHECK(j["channels"][1]["last"].get<double>() == 14.0);
  CHECK(j.contains("vendor"));
}

TEST_CASE("inspect --json prints its object for a Latin-1 header and a file name that is not UTF-8", "[cli]") {
  // A Windows export's "\xB5s" and a name with a Latin-1 byte made --json print nothing.
  ScratchFolder dir("inspect_latin1");
  const std::filesystem::path file = dir / "shot_\xE9.csv";
  {
    std::ofstream f(file, std::ios::binary);
    f << "Time (\xB5s),CH1 (V),CH2 (V)\n0,0.5,1\n2,0.25,2\n4,0,3\n";
  }
  const CliResult r = run_cli("inspect --json " + in_quotes(file));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["dt"].get<double>() == Approx(2e-6));
  CHECK(j["file"].get<std::string>().find("shot_\xEF\xBF\xBD.csv") != std::string::npos); // U+FFFD
}

TEST_CASE("analyse reports every file and goes on past a bad one", "[cli]") {
  ScratchFolder dir("analyse");
  write_shot(dir / "shot1.csv", 0.5e-3);
  write_shot(dir / "shot2.csv", 0.4e-3);
  { std::ofstream(dir / "shot3.csv") << "time,a,b\n0,1,2\n0.001,x,3\n"; }
  const CliResult r = run_cli("analyse " + in_quotes(dir.path()) + " --length 0.1 --density 1800 --json --table " +
                              in_quotes(dir / "summary.csv") + " --plots " + in_quotes(dir / "plots"));
  CHECK(r.exit_code == 1); // some files failed
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["files"].size() == 2);
  CHECK(j["files"][0]["median"]["vs_m_s"].get<double>() == Approx(200.0).epsilon(0.01));
  CHECK(j["files"][1]["median"]["vs_m_s"].get<double>() == Approx(250.0).epsilon(0.01));
  const auto& fmp = j["files"][0]["methods"]["first_main_peak"];
  CHECK(fmp["g0_pa"].get<double>() == Approx(1800.0 * std::pow(fmp["vs_m_s"].get<double>(), 2)));
  REQUIRE(j["errors"].size() == 1);
  const std::string error = j["errors"][0]["error"];
  CHECK(error.find("shot3.csv:3:") != std::string::npos); // file:line:column of the bad cell
  CHECK(r.err.find("shot3.csv") != std::string::npos);
  CHECK(std::filesystem::exists(dir / "plots" / "shot1.png"));
  CHECK(std::filesystem::exists(dir / "plots" / "shot2.png"));
  std::ifstream table(dir / "summary.csv");
  std::string header, row1, row2, row3, extra;
  std::getline(table, header), std::getline(table, row1), std::getline(table, row2), std::getline(table, row3);
  CHECK(header.rfind("file,median_vs_m_s", 0) == 0);
  CHECK(row1.find("shot1.csv") != std::string::npos);
  CHECK(row3.find("shot3.csv") != std::string::npos); // the failed file has its row, with the error
  CHECK(row3.find("error: ") != std::string::npos);
  CHECK_FALSE(std::getline(table, extra));
}

TEST_CASE("analyse reports a missing path and analyses the others", "[cli]") {
  ScratchFolder dir("missing");
  write_shot(dir / "good.csv");
  const CliResult r = run_cli("analyse /no/such/file.csv " + in_quotes(dir / "good.csv") + " --length 0.1 --density 1800 --json");
  CHECK(r.exit_code == 1);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["files"].size() == 1);
  REQUIRE(j["errors"].size() == 1);
  CHECK(j["errors"][0]["file"] == "/no/such/file.csv");
}

TEST_CASE("plots of same-named files in two folders do not overwrite each other", "[cli]") {
  ScratchFolder dir("plotnames");
  std::filesystem::create_directories(dir / "a"), std::filesystem::create_directories(dir / "b");
  write_shot(dir / "a" / "scope.csv"), write_shot(dir / "b" / "scope.csv");
  const CliResult r = run_cli("analyse " + in_quotes(dir / "a") + " " + in_quotes(dir / "b") +
                              " --length 0.1 --density 1800 --plots " + in_quotes(dir / "plots"));
  CHECK(r.exit_code == 0);
  CHECK(std::filesystem::exists(dir / "plots" / "scope.png"));
  CHECK(std::filesystem::exists(dir / "plots" / "scope_2.png"));
}

TEST_CASE("settings that cannot hold for any file are usage errors", "[cli]") {
  ScratchFolder dir("badsettings");
  write_shot(dir / "s.csv");
  for (const char* extra : {"--window 0.002,0.001", "--bandpass 3000,1000", "--length -1", "--no-filter --causal"}) {
    INFO(extra);
    const CliResult r = run_cli("analyse " + in_quotes(dir / "s.csv") + " --length 0.1 --density 1800 " + extra);
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
}

TEST_CASE("numbers in the wrong unit are usage errors that name the likely mistake", "[cli]") {
  // --length 97.5 (mm) and --density 1.85 (g/cm3) were taken without a word: Vs 1000x, G0 1e-3x off.
  ScratchFolder dir("units");
  write_shot(dir / "s.csv");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--length 97.5 --density 1800", "a length in mm? give it in m"},
      {"--length 1e300 --density 1800", "lies outside the plausible"},
      {"--length 0.1 --density 1.85", "a density in g/cm3 or t/m3? give it in kg/m3"},
      {"--length 0.1 --density 1800 --frequency 5", "a frequency in kHz? give it in Hz"},
      {"--length 0.1 --density 1800 --system-delay 12", "a delay in us or ms? give it in s"}};
  for (const auto& [options, hint] : cases) {
    INFO(options);
    const CliResult r = run_cli("analyse " + in_quotes(dir / "s.csv") + " " + options);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(hint));
  }
}

TEST_CASE("steps follow natural file order within a folder", "[cli]") {
  ScratchFolder dir("natural");
  // s2 and s10 sort apart by characters, together by number: steps {s1, s2} and {s10, s11}.
  write_shot(dir / "s1.csv", 0.5e-3), write_shot(dir / "s2.csv", 0.5e-3);
  write_shot(dir / "s10.csv", 0.4e-3), write_shot(dir / "s11.csv", 0.4e-3);
  const CliResult r = run_cli("analyse " + in_quotes(dir.path()) + " --length 0.1 --density 1800 --shots-per-step 2 --json");
  REQUIRE(r.exit_code == 0);
  const auto steps = nlohmann::json::parse(r.out)["steps"];
  REQUIRE(steps.size() == 2);
  CHECK(steps[0]["mean_median_vs_m_s"].get<double>() == Approx(200.0).epsilon(0.01));
  CHECK(steps[1]["mean_median_vs_m_s"].get<double>() == Approx(250.0).epsilon(0.01));
}

TEST_CASE("analyse of a folder of many files shows progress on stderr", "[cli]") {
  ScratchFolder dir("progress");
  for (int i = 0; i < 12; ++i) write_shot(dir / ("s" + std::to_string(10 + i) + ".csv"));
  const CliResult r = run_cli("analyse " + in_quotes(dir.path()) + " --length 0.1 --density 1800 --json");
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("analysing: 12/12") != std::string::npos);
  CHECK(nlohmann::json::parse(r.out)["files"].size() == 12);
}

TEST_CASE("analyse groups repeated shots into steps with their spread", "[cli]") {
  ScratchFolder dir("steps");
  write_shot(dir / "a1.csv", 0.5e-3), write_shot(dir / "a2.csv", 0.5e-3), write_shot(dir / "a3.csv", 0.5e-3);
  const CliResult r =
      run_cli("analyse " + in_quotes(dir.path()) + " --length 0.1 --density 1800 --shots-per-step 3 --stack --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["steps"].size() == 1);
  // Same path, independent noise: the three shots agree to far better than the thesis' 1.5 %.
  CHECK(j["steps"][0]["median_spread_percent"].get<double>() < 1.5);
  CHECK(j["steps"][0]["stacked"]["median"]["vs_m_s"].get<double>() == Approx(200.0).epsilon(0.01));
}

TEST_CASE("analyse without its required numbers is a usage error", "[cli]") {
  ScratchFolder dir("usage");
  write_shot(dir / "s.csv");
  const CliResult r = run_cli("analyse " + in_quotes(dir / "s.csv") + " --density 1800");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--length") != std::string::npos);
}

TEST_CASE("filter writes the processed trace that inspect reads back", "[cli]") {
  ScratchFolder dir("filter");
  write_shot(dir / "raw.csv");
  const CliResult r = run_cli("filter " + in_quotes(dir / "raw.csv") + " --lowpass 20000 --order 2 --causal --json --out " +
                              in_quotes(dir / "done.csv"));
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["samples"] == 3000);
  CHECK(j["notes"].dump().find("delays") != std::string::npos); // a causal filter says it delays
  const auto back = nlohmann::json::parse(run_cli("inspect --json " + in_quotes(dir / "done.csv")).out);
  CHECK(back["n"] == 3000);
}

TEST_CASE("a missing file is a run failure naming it", "[cli]") {
  const CliResult r = run_cli("analyse /no/such/folder --length 0.1 --density 1800");
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("/no/such/folder") != std::string::npos);
}

TEST_CASE("a table that cannot be written loses none of the results printed", "[cli]") {
  ScratchFolder dir("table_error");
  write_shot(dir / "s.csv");
  const auto table = dir / "no_such_folder" / "vs.csv"; // its folder does not exist
  const CliResult r = run_cli("analyse " + in_quotes(dir / "s.csv") + " --length 0.1 --density 1800 --json --table " +
                              in_quotes(table));
  CHECK(r.exit_code == 1);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j.at("files").size() == 1);
  CHECK(j["files"][0].at("median").at("vs_m_s").get<double>() == Approx(200.0).epsilon(0.02));
  REQUIRE(j.at("errors").size() == 1);
  CHECK(j["errors"][0].at("file") == table.string());
}
