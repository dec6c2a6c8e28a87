// The main job's specimen and headline on a reduced size: the commands that make the shipped
// specimens (compress --seed, relax) are reproducible, and `benderlab run` takes a shipped
// replicate, or prepares a missing one, and prints one headline with its interval.
#include <catch2/catch.hpp>

#include "run_cli.hpp"
#include "scratch_folder.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string reduced_scene = std::string(BENDERLAB_SOURCE_DIR) + "/experiments/wave_specimens/reduced_tall.toml";

// compress --seed N, then relax its load end into `file`.
void make_specimen(const ScratchFolder& scratch, const std::string& name, int seed, const fs::path& file) {
  const CliResult c = run_cli("compress " + in_quotes(reduced_scene) + " --seed " + std::to_string(seed) +
                              " --json --output " + in_quotes(scratch / name));
  INFO(c.err);
  REQUIRE(c.exit_code == 0);
  CHECK(nlohmann::json::parse(c.out).at("seed").get<int>() == seed);
  const CliResult r = run_cli("relax " + in_quotes(scratch / name / "snapshot_load_1_20kPa.h5") + " --output " +
                              in_quotes(file));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
}

// Points the main job at `dir` for the duration of a test.
struct SpecimenDirectory {
  explicit SpecimenDirectory(const fs::path& dir) { ::setenv("BENDERLAB_WAVE_SPECIMENS", dir.c_str(), 1); }
  ~SpecimenDirectory() { ::unsetenv("BENDERLAB_WAVE_SPECIMENS"); }
};

} // namespace

TEST_CASE("main job: the specimen commands are reproducible and run prints one headline", "[cli][main_job]") {
  const ScratchFolder scratch("main_job");
  const fs::path shipped = scratch / "shipped";
  fs::create_directories(shipped);
  fs::copy_file(reduced_scene, shipped / "water_ph4_tall.toml");
  make_specimen(scratch, "a", 7, shipped / "water_ph4_tall_seed_1.h5");
  make_specimen(scratch, "b", 7, scratch / "again.h5");
  make_specimen(scratch, "c", 8, scratch / "other.h5");

  // The same commands give the same specimen, bit for bit: the same test gives the same numbers.
  const auto bender = [&](const fs::path& file) {
    const CliResult r = run_cli("bender " + in_quotes(file) + " --json --no-linearity-check --output " +
                                in_quotes(scratch / ("test_" + file.stem().string())));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    return nlohmann::json::parse(r.out);
  };
  const auto first = bender(shipped / "water_ph4_tall_seed_1.h5");
  CHECK(bender(scratch / "again.h5").at("headline") == first.at("headline"));
  // Another seed is another specimen.
  CHECK(bender(scratch / "other.h5").at("specimen").at("void_ratio") != first.at("specimen").at("void_ratio"));

  // A compression wave by the same source, along z: the faster wave of the two.
  const CliResult p = run_cli("bender " + in_quotes(shipped / "water_ph4_tall_seed_1.h5") +
                              " --wave compression --json --no-linearity-check --output " + in_quotes(scratch / "p"));
  INFO(p.err);
  REQUIRE(p.exit_code == 0);
  const auto compression = nlohmann::json::parse(p.out);
  CHECK(compression.at("wave") == "compression");
  CHECK(first.at("wave") == "shear");
  CHECK(compression.at("headline").at("vs_m_s").get<double>() > first.at("headline").at("vs_m_s").get<double>());

  // The study's checks: half the time step, twice the record.
  const auto with = [&](const std::string& options) {
    const CliResult r = run_cli("bender " + in_quotes(shipped / "water_ph4_tall_seed_1.h5") + " " + options +
                                " --json --no-linearity-check --output " + in_quotes(scratch / "check"));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    return nlohmann::json::parse(r.out);
  };
  const auto half_dt = with("--time-step-scale 0.5");
  CHECK(half_dt.at("time_step_s").get<double>() == Approx(0.5 * first.at("time_step_s").get<double>()).epsilon(1e-12));
  const auto long_record = with("--record-scale 2");
  const double pulse_steps = 1.0 / first.at("pulse").at("frequency_hz").get<double>() / first.at("time_step_s").get<double>();
  CHECK(long_record.at("steps_per_run").get<double>() - pulse_steps ==
        Approx(2.0 * (first.at("steps_per_run").get<double>() - pulse_steps)).epsilon(0.01));

  const SpecimenDirectory pointed(shipped);
  const CliResult run = run_cli("run --seed 1 --json --output " + in_quotes(scratch / "run"));
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  const auto& h = doc.at("headline");
  const double vs = h.at("vs_m_s").get<double>();
  CHECK(vs > 0.0);
  REQUIRE(h.at("vs_ci95_m_s").size() == 2);
  CHECK(h.at("vs_ci95_m_s")[0].get<double>() <= vs);
  CHECK(h.at("vs_ci95_m_s")[1].get<double>() >= vs);
  const double rho = doc.at("density").at("dry_kg_m3").get<double>();
  CHECK(h.at("g0_pa").get<double>() == Approx(rho * vs * vs).epsilon(1e-12));
  // Water's mass in the pores: the saturated density, dry + 1000 n.
  const double e = doc.at("density").at("void_ratio").get<double>();
  CHECK(doc.at("density").at("saturated_kg_m3").get<double>() == Approx(rho + 1000.0 * e / (1.0 + e)).epsilon(1e-12));
  CHECK(h.at("g0_saturated_pa").get<double>() > h.at("g0_pa").get<double>());
  CHECK_FALSE(h.at("method").get<std::string>().empty());
  const auto& notes = doc.at("notes");
  CHECK(std::any_of(notes.begin(), notes.end(), [](const auto& n) {
    return n.template get<std::string>().find("water_ph4_tall_seed_1.h5 (replicate 1, shipped") != std::string::npos;
  }));
  // Without --seed: replicates 1-3 (2 and 3 prepared in memory here), and their mean with the
  // Student-t interval of the spread between them.
  const CliResult all = run_cli("run --json --output " + in_quotes(scratch / "all"));
  INFO(all.err);
  REQUIRE(all.exit_code == 0);
  const auto ensemble = nlohmann::json::parse(all.out);
  const auto& replicates = ensemble.at("replicates");
  REQUIRE(replicates.size() == 3);
  std::vector<double> v;
  for (const auto& r : replicates) v.push_back(r.at("headline").at("vs_m_s").get<double>());
  const double mean = (v[0] + v[1] + v[2]) / 3.0;
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double half = 4.302652729911275 * std::sqrt(ss / 2.0 / 3.0); // t(0.975, 2)
  const auto& eh = ensemble.at("headline");
  CHECK(eh.at("vs_m_s").get<double>() == Approx(mean).epsilon(1e-12));
  CHECK(eh.at("vs_ci95_m_s")[0].get<double>() == Approx(mean - half).epsilon(1e-9));
  CHECK(eh.at("vs_ci95_m_s")[1].get<double>() == Approx(mean + half).epsilon(1e-9));
  CHECK(replicates[0].at("headline").at("vs_m_s") == h.at("vs_m_s")); // replicate 1 is the --seed 1 test
  CHECK(std::filesystem::exists(scratch / "all" / "replicate_3" / "report.txt"));

  // A replicate that is not shipped is prepared from the scene with its seed.
  const CliResult other = run_cli("run --seed 4 --json --output " + in_quotes(scratch / "run4"));
  INFO(other.err);
  REQUIRE(other.exit_code == 0);
  const auto four = nlohmann::json::parse(other.out);
  const auto& four_notes = four.at("notes");
  CHECK(std::any_of(four_notes.begin(), four_notes.end(), [](const auto& n) {
    return n.template get<std::string>().find("prepared in memory with seed 4") != std::string::npos;
  }));
  CHECK(four.at("specimen").at("void_ratio") != doc.at("specimen").at("void_ratio"));
}
