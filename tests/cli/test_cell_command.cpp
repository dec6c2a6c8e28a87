// benderlab cell: a reduced periodic cell from the command line (its files, and the JSON agreeing
// with the CSV it wrote) and the handling of bad scene files.
#include <catch2/catch.hpp>

#include "csv_table.hpp"
#include "run_cli.hpp"
#include "scratch_folder.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace {

const std::string reduced = std::string(BENDERLAB_SOURCE_DIR) + "/experiments/periodic_cell/reduced_repulsive.toml";

} // namespace

TEST_CASE("cell runs a reduced periodic cell into its CSV, snapshots and plots", "[cli][cell]") {
  ScratchFolder dir("cell-reduced");
  const auto out = dir / "out";
  const CliResult r = run_cli("cell " + in_quotes(reduced) + " --output " + in_quotes(out) + " --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["scenes"].size() == 1);
  const auto& scene = j["scenes"][0];
  for (const auto& f : scene["files"]) CHECK(std::filesystem::file_size(f.get<std::string>()) > 0);
  CHECK(scene["files"].size() == 5); // two snapshots with their XDMF files, the CSV
  for (const auto& png : j["plots"]) CHECK(std::filesystem::file_size(png.get<std::string>()) > 0);
  CHECK(j["plots"].size() == 4);

  const CsvTable csv = read_csv_table(out / "reduced_repulsive.csv");
  const std::vector<std::string>& stages = csv.cells.at("stage");
  CHECK(std::set<std::string>(stages.begin(), stages.end()) ==
        std::set<std::string>{"gas", "isotropic_compression", "relaxation", "oedometer"});
  CHECK(stages.front() == "gas");
  CHECK(stages.back() == "oedometer");
  // The JSON's end states are the CSV's rows at the ends of the stages.
  CHECK(csv.numbers("void_ratio").back() == Approx(scene["oedometer"]["end"]["void_ratio"].get<double>()).epsilon(1e-9));
  CHECK(csv.numbers("stress_zz_pa").back() ==
        Approx(scene["oedometer"]["end"]["stress_zz_pa"].get<double>()).epsilon(1e-9));
  CHECK(csv.numbers("void_ratio").front() == Approx(3.0).epsilon(1e-9));
  CHECK(scene["isotropic_compression"]["end"]["spring_energy_j"].get<double>() >= 2400.0);
}

TEST_CASE("cell with a bad scene exits 1 naming file and line", "[cli][cell]") {
  ScratchFolder dir("cell-bad");
  {
    std::ifstream good(reduced);
    std::stringstream text;
    text << good.rdbuf();
    std::string scene = text.str();
    const auto at = scene.find("charge = -1");
    REQUIRE(at != std::string::npos);
    scene.replace(at, 11, "charge = -2");
    std::ofstream(dir / "typo.toml") << scene;
  }
  const auto out = dir / "out";
  const CliResult r = run_cli("cell " + in_quotes(reduced) + " " + in_quotes(dir / "typo.toml") + " --output " +
                              in_quotes(out));
  CHECK(r.exit_code == 1);
  INFO(r.err);
  CHECK(r.err.find("typo.toml:20:10: cell.charge: must be -1, 0 or 1, found -2") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out)); // scenes are read before anything runs
  const CliResult twice = run_cli("cell " + in_quotes(reduced) + " " + in_quotes(reduced) + " --output " + in_quotes(out));
  CHECK(twice.exit_code == 2);
  CHECK(twice.err.find("reduced_repulsive") != std::string::npos);
}
