// A compression path run on a specimen prepared by an earlier run (compress_prepared) is the rest
// of that earlier run, bit for bit, and a specimen of another material or make-up is refused.
#include <catch2/catch.hpp>

#include "compression_result_checks.hpp"
#include "scratch_folder.hpp"

#include "benderlab/dem/snapshot.hpp"
#include "benderlab/experiments/compression_run.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace benderlab;
using experiments::CompressionResult;
using experiments::MilestoneKind;

namespace {

const std::filesystem::path reduced_scene = std::filesystem::path(BENDERLAB_TEST_DATA_DIR).parent_path().parent_path() /
                                            "experiments" / "compression" / "reduced_water_ph4.toml";

std::string reduced_scene_text() {
  std::ifstream in(reduced_scene);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The reduced scene with one line replaced (the line must be there).
experiments::CompressionScene reduced_scene_with(const std::string& line, const std::string& replacement) {
  std::string text = reduced_scene_text();
  const std::size_t at = text.find(line);
  REQUIRE(at != std::string::npos);
  text.replace(at, line.size(), replacement);
  return experiments::parse_compression_scene(text, "changed.toml");
}

// Runs the reduced scene from the gas, writing its preparation snapshot as `benderlab compress` does.
CompressionResult whole_run_writing_preparation(const experiments::CompressionScene& scene,
                                                const std::filesystem::path& snapshot) {
  return experiments::run_compression(
      scene, {}, [&](const experiments::Milestone& m, const dem::System<2>& system) {
        if (m.kind == MilestoneKind::preparation) dem::write_snapshot(snapshot, system, scene.system);
      });
}

} // namespace

TEST_CASE("the path on a prepared specimen is the rest of the run that prepared it", "[experiments][compression]") {
  const experiments::CompressionScene scene = experiments::load_compression_scene(reduced_scene);
  const ScratchFolder scratch("compression-prepared");
  const CompressionResult whole = whole_run_writing_preparation(scene, scratch / "snapshot_preparation.h5");
  const CompressionResult path =
      experiments::compress_prepared(scene, dem::read_snapshot<2>(scratch / "snapshot_preparation.h5"), "prepared.h5");

  // The whole run's records from the end of preparation on, milestones shifted by as many records.
  REQUIRE(whole.milestones.front().kind == MilestoneKind::preparation);
  const std::size_t prepared_at = whole.milestones.front().record;
  CompressionResult expected = whole;
  expected.records.erase(expected.records.begin(), expected.records.begin() + static_cast<std::ptrdiff_t>(prepared_at));
  for (experiments::Milestone& m : expected.milestones) m.record -= prepared_at;
  REQUIRE(expected.records.size() > 10);
  CHECK(path.time_step_s == whole.time_step_s);
  test::require_same_result(expected, path);
}

TEST_CASE("a prepared specimen of another material or make-up is refused, naming the difference",
          "[experiments][compression]") {
  const experiments::CompressionScene scene = experiments::load_compression_scene(reduced_scene);
  const ScratchFolder scratch("compression-prepared-refused");
  const std::filesystem::path file = scratch / "snapshot_preparation.h5";
  whole_run_writing_preparation(scene, file);
  const dem::Snapshot<2> prepared = dem::read_snapshot<2>(file);

  const auto refusal = [&](const experiments::CompressionScene& other) {
    try {
      experiments::compress_prepared(other, prepared, "prepared.h5");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(refusal(reduced_scene_with("stiffness_n_m = 0.5", "stiffness_n_m = 40.0")),
             Catch::Contains("prepared.h5: not the specimen of scene changed.toml") &&
                 Catch::Contains("coulomb.stiffness_n_m is 0.5 in the prepared specimen, 40 in the scene"));
  CHECK_THAT(refusal(reduced_scene_with("friction_coefficient = 0.3", "friction_coefficient = 0.5")),
             Catch::Contains("contact.friction_coefficient is 0.3 in the prepared specimen, 0.5 in the scene"));
  CHECK_THAT(refusal(reduced_scene_with("rods = 12", "rods = 13")), Catch::Contains("the number of spheres"));
  CHECK_THAT(refusal(reduced_scene_with("charges = \"ends_positive\"", "charges = \"all_negative\"")),
             Catch::Contains("sphere 0's charge (specimen.charges) is 1 in the prepared specimen, -1 in the scene"));
  CHECK_THAT(refusal(reduced_scene_with("[run]", "[run]\ntime_step_fraction = 0.01")),
             Catch::Contains("run.time_step_fraction"));
  // What only makes the gas (seed, void ratio) or prepares it does not matter to the path.
  CHECK(refusal(reduced_scene_with("seed = 21", "seed = 22")) == "accepted");
}
