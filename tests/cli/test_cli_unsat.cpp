// benderlab unsat: the Chapter 2 model from the command line, against the thesis' numbers.
#include <catch2/catch.hpp>

#include "run_cli.hpp"
#include "scratch_folder.hpp"

#include "benderlab/models/specimen_water.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

namespace {
const std::string thesis_scene = std::string(BENDERLAB_SOURCE_DIR) + "/experiments/unsat/thesis_sand.toml";
}

TEST_CASE("unsat calibrate reproduces the kn0 ratio and meniscus stress of thesis Table 2.4", "[cli][unsat]") {
  // G0_res / G0_sat = ((22.7 + 10) / 10)^(1/3) at a 10 kPa cell pressure means 22.7 kPa.
  const double g0_sat = 120e6, g0_res = g0_sat * std::cbrt(32.7 / 10.0);
  const std::string common = "unsat calibrate --json --g0-sat " + std::to_string(g0_sat) + " --g0-res " +
                             std::to_string(g0_res) + " --cell-pressure 10000 --radius 1.5e-4";
  const CliResult sc = run_cli(common + " --packing simple_cubic");
  const CliResult bcc = run_cli(common + " --packing body_centred_cubic");
  REQUIRE(sc.exit_code == 0);
  REQUIRE(bcc.exit_code == 0);
  const auto a = nlohmann::json::parse(sc.out), b = nlohmann::json::parse(bcc.out);
  CHECK(a["kn0_n_per_m1_5"].get<double>() / b["kn0_n_per_m1_5"].get<double>() == Approx(99503.6 / 40084.5).epsilon(1e-5));
  CHECK(a["meniscus_stress_pa"].get<double>() == Approx(22.7e3).epsilon(1e-5));
  CHECK(b["meniscus_stress_pa"].get<double>() == Approx(22.7e3).epsilon(1e-5));
}

TEST_CASE("unsat predict on the thesis scene bounds G0 on every step of the cycle", "[cli][unsat]") {
  ScratchFolder dir("unsat-predict");
  const CliResult r = run_cli("unsat predict '" + thesis_scene + "' --json --table '" + (dir / "g0.csv").string() +
                              "' --plots '" + (dir / "plots").string() + "'");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["kn0_n_per_m1_5"].get<double>() == Approx(99503.6e3));
  REQUIRE(j["steps"].size() == 17); // 9 drying + 8 wetting reservoir heights in the scene
  for (const auto& step : j["steps"]) {
    // The bottom of the specimen is wetter (lower suction) than its top: the lower bound.
    CHECK(step["bottom"]["suction_pa"].get<double>() < step["top"]["suction_pa"].get<double>());
    CHECK(step["bottom"]["g0_pa"].get<double>() <= step["top"]["g0_pa"].get<double>());
  }
  // Hydrostatic: 12.5 cm of water between top and bottom is 1.226 kPa.
  const auto& first = j["steps"][0];
  CHECK(first["top"]["suction_pa"].get<double>() - first["bottom"]["suction_pa"].get<double>() ==
        Approx(1000.0 * 9.81 * 0.125));
  CHECK(std::filesystem::exists(dir / "plots" / "g0_bounds.png"));
  std::ifstream table(dir / "g0.csv");
  std::string header;
  std::getline(table, header);
  CHECK(header.rfind("path,reservoir_height_m", 0) == 0);
}

TEST_CASE("unsat case shows stiffer-on-wetting for soil A and not for soil B", "[cli][unsat]") {
  const auto a = nlohmann::json::parse(run_cli("unsat case A --json").out);
  const auto b = nlohmann::json::parse(run_cli("unsat case B --json").out);
  CHECK(a["stiffer_on_wetting"] == true);
  CHECK(a["monotonic_on_drying"] == true);
  CHECK(b["stiffer_on_wetting"] == false);
  CHECK(b["monotonic_on_drying"] == false);
}

TEST_CASE("a bad unsat scene names the file and what is wrong", "[cli][unsat]") {
  ScratchFolder dir("unsat-bad");
  { std::ofstream(dir / "syntax.toml") << "[specimen]\nheight_m = = 1\n"; }
  const CliResult syntax = run_cli("unsat predict '" + (dir / "syntax.toml").string() + "'");
  CHECK(syntax.exit_code == 1);
  CHECK(syntax.err.find("syntax.toml:2:") != std::string::npos);
  { std::ofstream(dir / "missing.toml") << "[specimen]\nheight_m = 0.125\ndiameter_m = 0.1\n"; }
  const CliResult missing = run_cli("unsat predict '" + (dir / "missing.toml").string() + "'");
  CHECK(missing.exit_code == 1);
  CHECK(missing.err.find("[specimen] porosity: missing") != std::string::npos);
}

TEST_CASE("unsat fit recovers Table 2.3 from water volumes generated with it", "[cli][unsat]") {
  using namespace benderlab::models;
  const Specimen specimen;
  const RetentionModel truth = thesis_table_2_3(0.03, 0.96 * specimen.porosity);
  ScratchFolder dir("unsat-fit");
  {
    std::ofstream csv(dir / "volumes.csv");
    csv.precision(17);
    csv << "reservoir_height_m,water_volume_m3,path\n";
    const std::vector<double> drying{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.3};
    for (double h : drying) csv << h << "," << drying_water_volume_m3(specimen, truth, h) << ",drying\n";
    const WettingStart start{1.3, 4};
    for (double h : {1.0, 0.8, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1, 0.0})
      csv << h << "," << wetting_water_volume_m3(specimen, truth, start, h) << ",wetting\n";
  }
  const CliResult r = run_cli("unsat fit '" + (dir / "volumes.csv").string() + "' --theta-saturated " +
                              std::to_string(truth.theta_saturated) + " --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["drying"]["alpha_per_kpa"]["value"].get<double>() == Approx(0.25).epsilon(1e-4));
  CHECK(j["drying"]["n"]["value"].get<double>() == Approx(4.0).epsilon(1e-4));
  CHECK(j["wetting"]["alpha_per_kpa"]["value"].get<double>() == Approx(0.12).epsilon(1e-3));
  CHECK(j["wetting"]["n"]["value"].get<double>() == Approx(5.98).epsilon(1e-3));
  CHECK(j["wetting"]["s_star_kpa"]["value"].get<double>() == Approx(-6.85).epsilon(1e-3));
}

TEST_CASE("unsat predict compares measured G0 with the model's bounds", "[cli][unsat]") {
  ScratchFolder dir("unsat-measured");
  std::stringstream base;
  base << std::ifstream(thesis_scene).rdbuf();
  std::string scene = base.str();
  // One value far above any bound, one at the first drying step's bounds' midpoint (computed below).
  scene += "\n[[measured]]\npath = \"drying\"\nreservoir_height_m = 0.4\ng0_pa = 1.0e9\n";
  { std::ofstream(dir / "scene.toml") << scene; }
  const auto plain = nlohmann::json::parse(run_cli("unsat predict '" + (dir / "scene.toml").string() + "' --json").out);
  const auto& step = plain["steps"][4]; // drying at 0.4 m
  REQUIRE(step["reservoir_height_m"].get<double>() == Approx(0.4));
  const double mid = 0.5 * (step["bottom"]["g0_pa"].get<double>() + step["top"]["g0_pa"].get<double>());
  scene += "\n[[measured]]\npath = \"drying\"\nreservoir_height_m = 0.4\ng0_pa = " + std::to_string(mid) + "\n";
  { std::ofstream(dir / "scene.toml") << scene; }
  const auto j = nlohmann::json::parse(run_cli("unsat predict '" + (dir / "scene.toml").string() + "' --json").out);
  REQUIRE(j["measured"].size() == 2);
  CHECK(j["measured"][0]["within_bounds"] == false);
  CHECK(j["measured"][0]["error_to_nearest_bound_percent"].get<double>() > 100.0);
  CHECK(j["measured"][1]["within_bounds"] == true);
}
