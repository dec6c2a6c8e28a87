// benderlab compress: the reduced water pH 4 scene from the command line (curve, pictures,
// snapshots, summary), and a bad scene file.
#include <catch2/catch.hpp>

#include "csv_table.hpp"
#include "run_cli.hpp"
#include "scratch_folder.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string reduced_scene = std::string(BENDERLAB_SOURCE_DIR) + "/experiments/compression/reduced_water_ph4.toml";

// Void ratio at the last row of `stage`.
double last_void_ratio(const CsvTable& curve, const std::string& stage) {
  const std::vector<std::string>& stages = curve.cells.at("stage");
  const auto at = std::find(stages.rbegin(), stages.rend(), stage);
  REQUIRE(at != stages.rend());
  return curve.numbers("void_ratio")[static_cast<std::size_t>(stages.rend() - at) - 1];
}

} // namespace

TEST_CASE("compress runs a reduced scene into a curve pictures and snapshots", "[cli][compress]") {
  const ScratchFolder scratch("compress-reduced");
  const auto out = scratch / "out";
  const CliResult r = run_cli("compress " + in_quotes(reduced_scene) + " --output " + in_quotes(out) + " --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);

  const CsvTable curve = read_csv_table(out / "curve.csv");
  for (const char* column : {"stage", "step", "time_s", "void_ratio", "top_stress_pa", "bottom_stress_pa",
                             "vertical_stress_pa", "horizontal_stress_pa", "average_stress_zz_pa",
                             "average_stress_xx_pa", "mechanical_contacts_per_rod", "long_range_interactions_per_rod",
                             "edge_to_face_contacts", "kinetic_j", "elastic_j"}) {
    INFO(column);
    CHECK(std::find(curve.header.begin(), curve.header.end(), column) != curve.header.end());
  }
  // Loading packs the rods closer (e falls), unloading lets them swell (e rises).
  const double prepared = last_void_ratio(curve, "relaxation");
  const double loaded = last_void_ratio(curve, "load_1_40kPa");
  const double unloaded = last_void_ratio(curve, "unload_1_10kPa");
  const double reloaded = last_void_ratio(curve, "load_2_80kPa");
  CHECK(loaded < prepared);
  CHECK(unloaded > loaded);
  CHECK(reloaded < unloaded);

  for (const char* name : {"preparation", "load_1_40kPa", "unload_1_10kPa", "load_2_80kPa"}) {
    INFO(name);
    CHECK(std::filesystem::file_size(out / ("configuration_" + std::string(name) + ".png")) > 1000);
    CHECK(std::filesystem::exists(out / ("snapshot_" + std::string(name) + ".h5")));
  }
  CHECK(std::filesystem::exists(out / "snapshot_hold_20kPa.h5"));
  CHECK_FALSE(std::filesystem::exists(out / "configuration_hold_20kPa.png")); // holds are for bender tests
  CHECK(std::filesystem::file_size(out / "e_log_stress.png") > 1000);

  const auto doc = nlohmann::json::parse(r.out);
  CHECK(doc["initial_void_ratio"].get<double>() == Approx(prepared).epsilon(1e-9));
  REQUIRE(doc["fits"].size() == 3);
  CHECK(doc["fits"][0]["index"] == "Cc");
  CHECK(doc["fits"][1]["index"] == "Cs");
  CHECK(doc["fits"][2]["index"] == "Cc");
  CHECK(doc["milestones"].size() == 5);
  // Nothing left under a temporary name.
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    INFO(entry.path());
    CHECK(entry.path().filename().string().find("tmp") == std::string::npos);
    CHECK(entry.path().filename().string().find("partial") == std::string::npos);
  }
}

TEST_CASE("compress with a bad scene exits 1 naming file and line and writes nothing", "[cli][compress]") {
  const ScratchFolder scratch("compress-bad");
  std::size_t typo_line = 0;
  {
    std::ifstream good(reduced_scene);
    std::stringstream text;
    text << good.rdbuf();
    std::string scene = text.str();
    const auto at = scene.find("wall_step_m");
    REQUIRE(at != std::string::npos);
    typo_line = 1 + static_cast<std::size_t>(std::count(scene.begin(), scene.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    scene.replace(at, 11, "wall_stp_m");
    std::ofstream(scratch / "typo.toml") << scene;
  }
  const auto out = scratch / "out";
  const CliResult r = run_cli("compress " + in_quotes(scratch / "typo.toml") + " --output " + in_quotes(out));
  CHECK(r.exit_code == 1);
  INFO(r.err);
  CHECK(r.err.find("typo.toml:" + std::to_string(typo_line) +
                    ":1: oedometer.wall_stp_m: unknown key (oedometer takes wall_step_m") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("compress --prepared runs the path on an earlier run's specimen and refuses another material",
          "[cli][compress]") {
  const ScratchFolder scratch("compress-prepared");
  const auto whole = scratch / "whole";
  REQUIRE(run_cli("compress " + in_quotes(reduced_scene) + " --output " + in_quotes(whole)).exit_code == 0);
  const auto prepared = whole / "snapshot_preparation.h5";

  const auto path = scratch / "path";
  const CliResult r = run_cli("compress " + in_quotes(reduced_scene) + " --prepared " + in_quotes(prepared) +
                              " --output " + in_quotes(path) + " --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(nlohmann::json::parse(r.out)["prepared_from"] == prepared.string());
  // Its curve is the whole run's from the end of preparation on, to the last digit.
  const auto lines = [](const std::filesystem::path& file) {
    std::ifstream in(file);
    std::vector<std::string> all;
    for (std::string line; std::getline(in, line);) all.push_back(line);
    return all;
  };
  const std::vector<std::string> whole_curve = lines(whole / "curve.csv");
  const std::vector<std::string> path_curve = lines(path / "curve.csv");
  REQUIRE(path_curve.size() > 10);
  REQUIRE(path_curve[1].rfind("relaxation,", 0) == 0);
  const auto from = std::find(whole_curve.begin(), whole_curve.end(), path_curve[1]);
  REQUIRE(from != whole_curve.end());
  CHECK(std::vector<std::string>(from, whole_curve.end()) ==
        std::vector<std::string>(path_curve.begin() + 1, path_curve.end()));

  const auto refused = scratch / "refused";
  const CliResult air = run_cli("compress " + in_quotes(std::string(BENDERLAB_SOURCE_DIR) + "/experiments/chapter4/air.toml") +
                                " --prepared " + in_quotes(prepared) + " --output " + in_quotes(refused));
  CHECK(air.exit_code == 1);
  INFO(air.err);
  CHECK(air.err.find("snapshot_preparation.h5: not the specimen of scene") != std::string::npos);
  CHECK(air.err.find("coulomb.stiffness_n_m is 0.5 in the prepared specimen, 40 in the scene") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(refused)); // refused before anything was written
}
