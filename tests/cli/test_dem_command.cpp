// benderlab dem: Appendix B scenes from the command line, checked against the contact law and the
// analytic approach of two charged spheres, and the handling of bad scene files.
#include <catch2/catch.hpp>

#include "csv_table.hpp"
#include "run_cli.hpp"
#include "scratch_folder.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string appendix_b = std::string(BENDERLAB_SOURCE_DIR) + "/experiments/appendix_b/";

// The Appendix B pair: 1 kg spheres (reduced mass 0.5 kg) 2.5 m apart closing at 10 m/s,
// kCoul 10 N/m over a 1 m range in the k10 scenes.
constexpr double reduced_mass_kg = 0.5, closing_speed_m_s = 10.0, gap_m = 2.5;
constexpr double coulomb_stiffness_n_m = 10.0, range_m = 1.0;

// Time of the first sample in contact (overlap > 0).
double first_contact_s(const CsvTable& csv) {
  const auto& overlap = csv.numbers("overlap_m");
  for (std::size_t k = 0; k < overlap.size(); ++k) {
    if (overlap[k] > 0.0) return csv.numbers("time_s")[k];
  }
  return -1.0;
}

// Free flight to the edge of the range, then the gap closes under kCoul: a sine for like charges,
// a hyperbolic sine for unlike ones (m u'' = -+ kCoul u with u = range - gap).
double analytic_contact_s(bool repulsive) {
  const double omega = std::sqrt(coulomb_stiffness_n_m / reduced_mass_kg);
  const double reach = range_m * omega / closing_speed_m_s;
  return (gap_m - range_m) / closing_speed_m_s + (repulsive ? std::asin(reach) : std::asinh(reach)) / omega;
}

} // namespace

TEST_CASE("dem runs Appendix B scenes into CSV files and overlay plots", "[cli][dem]") {
  ScratchFolder dir("dem-appendix-b");
  const auto out = dir / "out";
  std::string scenes;
  for (const char* name : {"no_charge", "repulsion_k10", "attraction_k10"}) {
    scenes += in_quotes(appendix_b + name + ".toml") + " ";
  }
  const CliResult r = run_cli("dem " + scenes + "--output " + in_quotes(out) + " --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* png : {"force_overlap.png", "force_overlap_gap.png", "elastic_energy.png"}) {
    CHECK(std::filesystem::exists(out / png));
  }
  const CsvTable none = read_csv_table(out / "no_charge.csv");
  const CsvTable repulsion = read_csv_table(out / "repulsion_k10.csv");
  const CsvTable attraction = read_csv_table(out / "attraction_k10.csv");
  for (const char* column :
       {"time_s", "kinetic_j", "elastic_j", "normal_elastic_j", "coulomb_j", "total_j", "overlap_m", "normal_force_n"}) {
    INFO(column);
    CHECK(std::find(repulsion.header.begin(), repulsion.header.end(), column) != repulsion.header.end());
  }
  // The thesis: repulsion slows the approach and delays contact, attraction speeds it up.
  CHECK(first_contact_s(repulsion) > first_contact_s(none));
  CHECK(first_contact_s(attraction) < first_contact_s(none));

  // At the most negative recorded overlap inside the range the force is the ramp kCoul (delta + range).
  for (const auto* csv : {&repulsion, &attraction}) {
    const double sign = csv == &repulsion ? 1.0 : -1.0;
    const auto& overlap = csv->numbers("overlap_m");
    std::size_t deepest = overlap.size();
    for (std::size_t k = 0; k < overlap.size(); ++k) {
      if (overlap[k] > -range_m && (deepest == overlap.size() || overlap[k] < overlap[deepest])) deepest = k;
    }
    REQUIRE(deepest < overlap.size());
    CHECK(overlap[deepest] < -0.99 * range_m); // a sample near the edge of the range, not in contact
    const double expected = sign * coulomb_stiffness_n_m * (overlap[deepest] + range_m);
    CHECK(csv->numbers("normal_force_n")[deepest] == Approx(expected).epsilon(1e-6));
  }

  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["scenes"].size() == 3);
  CHECK(j["scenes"][0]["contact_start_s"].get<double>() == Approx(gap_m / closing_speed_m_s).epsilon(1e-9));
  CHECK(j["scenes"][1]["contact_start_s"].get<double>() == Approx(analytic_contact_s(true)).epsilon(1e-6));
  CHECK(j["scenes"][2]["contact_start_s"].get<double>() == Approx(analytic_contact_s(false)).epsilon(1e-6));
  CHECK(j["plots"].size() == 3);
}

TEST_CASE("dem with a bad scene exits 1 naming file and line and writes nothing", "[cli][dem]") {
  ScratchFolder dir("dem-bad");
  {
    std::ifstream good(appendix_b + "no_charge.toml");
    std::stringstream text;
    text << good.rdbuf();
    std::string scene = text.str();
    const auto at = scene.find("duration_s");
    REQUIRE(at != std::string::npos);
    scene.replace(at, 10, "duraton_s");
    std::ofstream(dir / "typo.toml") << scene;
  }
  const auto out = dir / "out";
  // The good scene comes first: it must not be written either.
  const CliResult r = run_cli("dem " + in_quotes(appendix_b + "no_charge.toml") + " " + in_quotes(dir / "typo.toml") +
                              " --output " + in_quotes(out));
  CHECK(r.exit_code == 1);
  INFO(r.err);
  CHECK(r.err.find("typo.toml:10:1: run.duraton_s: unknown key (run takes dimension, duration_s") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("dem usage errors exit 2", "[cli][dem]") {
  ScratchFolder dir("dem-usage");
  CHECK(run_cli("dem " + in_quotes(appendix_b + "no_charge.toml")).exit_code == 2); // no --output
  const CliResult twice = run_cli("dem " + in_quotes(appendix_b + "no_charge.toml") + " " +
                                  in_quotes(appendix_b + "no_charge.toml") + " --output " + in_quotes(dir / "out"));
  CHECK(twice.exit_code == 2);
  CHECK(twice.err.find("no_charge") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "out"));
}

// The thesis' acidic edge-to-face arrangement: the positive end of a standing rod is drawn onto the
// negative face of a lying one, so the run must end with a mechanical contact between them.
TEST_CASE("dem draws the last state of a pseudo-2-D rod scene", "[cli][dem]") {
  const ScratchFolder scratch("dem-rods");
  const std::string scene = std::string(BENDERLAB_SOURCE_DIR) + "/experiments/rods/edge_to_face_ph4.toml";
  const CliResult r = run_cli("dem " + in_quotes(scene) + " --output " + in_quotes(scratch.path()) + " --json");
  REQUIRE(r.exit_code == 0);
  const auto doc = nlohmann::json::parse(r.out);
  const std::filesystem::path png = scratch / "edge_to_face_ph4_configuration.png";
  CHECK(std::find(doc["plots"].begin(), doc["plots"].end(), png.string()) != doc["plots"].end());
  CHECK(std::filesystem::file_size(png) > 10000);
  const CsvTable csv = read_csv_table(scratch / "edge_to_face_ph4.csv");
  // Attraction turns into contact: elastic energy falls below zero (Coulombian potential) first.
  CHECK(csv.numbers("coulomb_j").back() < 0.0);
  CHECK(csv.numbers("normal_elastic_j").back() > 0.0);
}
