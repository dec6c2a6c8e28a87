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

// Runs a scene from the gas, writing a snapshot at every milestone into `folder` as `benderlab
// compress` does (snapshot_preparation.h5, snapshot_hold_20kPa.h5, ...).
CompressionResult whole_run_writing_snapshots(const experiments::CompressionScene& scene,
                                              const std::filesystem::path& folder) {
  return experiments::run_compression(scene, {}, [&](const experiments::Milestone& m, const dem::System<2>& system) {
    dem::write_snapshot(folder / ("snapshot_" + m.name + ".h5"), system, scene.system);
  });
}

// The part of `whole` from the end of its preparation on, as a run from a prepared specimen gives it.
CompressionResult from_preparation_on(CompressionResult whole) {
  REQUIRE(whole.milestones.front().kind == MilestoneKind::preparation);
  const std::size_t prepared_at = whole.milestones.front().record;
  whole.records.erase(whole.records.begin(), whole.records.begin() + static_cast<std::ptrdiff_t>(prepared_at));
  for (experiments::Milestone& m : whole.milestones) m.record -= prepared_at;
  REQUIRE(whole.records.size() > 10);
  return whole;
}

} // namespace

TEST_CASE("the path on a prepared specimen is the rest of the run that prepared it", "[experiments][compression]") {
  const experiments::CompressionScene scene = experiments::load_compression_scene(reduced_scene);
  const ScratchFolder scratch("compression-prepared");
  const CompressionResult whole = whole_run_writing_snapshots(scene, scratch.path());
  const CompressionResult path =
      experiments::compress_prepared(scene, dem::read_snapshot<2>(scratch / "snapshot_preparation.h5"), "prepared.h5");
  CHECK(path.time_step_s == whole.time_step_s);
  test::require_same_result(from_preparation_on(whole), path);
}

TEST_CASE("another path on a shared preparation is that path's run from the gas", "[experiments][compression]") {
  const experiments::CompressionScene scene = experiments::load_compression_scene(reduced_scene);
  const ScratchFolder scratch("compression-prepared-other-path");
  whole_run_writing_snapshots(scene, scratch.path());
  // One load with two holds instead of load, unload, reload with one; records twice as often.
  std::string text = reduced_scene_text();
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"path = [{ load_to_pa = 40e3 }, { unload_to_pa = 10e3 }, "
                                                                    "{ load_to_pa = 80e3 }]",
                                                                    "path = [{ load_to_pa = 60e3 }]"},
                                 {"hold_points_pa = [20e3]", "hold_points_pa = [20e3, 30e3]"},
                                 {"record_every_steps = 200", "record_every_steps = 100"}}) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  }
  const experiments::CompressionScene other = experiments::parse_compression_scene(text, "other_path.toml");
  const CompressionResult path =
      experiments::compress_prepared(other, dem::read_snapshot<2>(scratch / "snapshot_preparation.h5"), "prepared.h5");
  REQUIRE(path.milestones.size() == 4); // preparation, two holds, the load's end
  test::require_same_result(from_preparation_on(experiments::run_compression(other)), path);
}

TEST_CASE("a prepared specimen of another material or make-up is refused, naming the difference",
          "[experiments][compression]") {
  const experiments::CompressionScene scene = experiments::load_compression_scene(reduced_scene);
  const ScratchFolder scratch("compression-prepared-refused");
  whole_run_writing_snapshots(scene, scratch.path());
  const dem::Snapshot<2> prepared = dem::read_snapshot<2>(scratch / "snapshot_preparation.h5");

  const auto refusal = [](const experiments::CompressionScene& other, const dem::Snapshot<2>& snapshot) {
    try {
      experiments::check_prepared_specimen(other, snapshot, "prepared.h5");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const auto refusal_by = [&](const experiments::CompressionScene& other) { return refusal(other, prepared); };
  CHECK_THAT(refusal_by(reduced_scene_with("stiffness_n_m = 0.5", "stiffness_n_m = 40.0")),
             Catch::Contains("prepared.h5: not the specimen of scene changed.toml") &&
                 Catch::Contains("coulomb.stiffness_n_m is 0.5 in the prepared specimen, 40 in the scene"));
  CHECK_THAT(refusal_by(reduced_scene_with("friction_coefficient = 0.3", "friction_coefficient = 0.5")),
             Catch::Contains("contact.friction_coefficient is 0.3 in the prepared specimen, 0.5 in the scene"));
  CHECK_THAT(refusal_by(reduced_scene_with("rods = 12", "rods = 13")), Catch::Contains("the number of spheres"));
  CHECK_THAT(refusal_by(reduced_scene_with("charges = \"ends_positive\"", "charges = \"all_negative\"")),
             Catch::Contains("sphere 0's charge (specimen.charges) is 1 in the prepared specimen, -1 in the scene"));
  CHECK_THAT(refusal_by(reduced_scene_with("[run]", "[run]\ntime_step_fraction = 0.01")),
             Catch::Contains("run.time_step_fraction"));
  CHECK_THAT(refusal_by(reduced_scene_with("void_ratio = 20.0", "void_ratio = 20.0\nlaterally_periodic = true")),
             Catch::Contains("the number of walls is 4 in the prepared specimen, 2 in the scene"));
  // A hold point is not a preparation: the oedometer's damping is set there.
  CHECK_THAT(refusal(scene, dem::read_snapshot<2>(scratch / "snapshot_hold_20kPa.h5")),
             Catch::Contains("background damping") && Catch::Contains("is 3.16e-10 in the prepared specimen, 3.16e-09"));
  // What only makes the gas (seed, void ratio) does not matter to the path.
  CHECK(refusal_by(scene) == "accepted");
  CHECK(refusal_by(reduced_scene_with("seed = 21", "seed = 22")) == "accepted");
}
