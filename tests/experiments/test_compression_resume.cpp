// Interrupting a compression run and going on from its checkpoint and snapshot file gives the run
// that was never interrupted, bit for bit: the same records, milestones and Cc / Cs fits, whether
// it stopped in the isotropic compression, the relaxation or on the oedometer path, once or twice.
#include <catch2/catch.hpp>

#include "compression_result_checks.hpp"
#include "scratch_folder.hpp"

#include "benderlab/dem/snapshot.hpp"
#include "benderlab/experiments/compression_run.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

using namespace benderlab;
using experiments::CompressionCheckpoint;
using experiments::CompressionRecord;
using experiments::CompressionResult;
using test::require_same_result;

namespace {

const std::filesystem::path reduced_scene = std::filesystem::path(BENDERLAB_TEST_DATA_DIR).parent_path().parent_path() /
                                            "experiments" / "compression" / "reduced_water_ph4.toml";

// Stops at the first progress report at or after `step`, writing the system to `snapshot`.
struct Interruption {
  std::uint64_t step;
  std::filesystem::path snapshot;
  const experiments::CompressionScene& scene;
  std::optional<CompressionCheckpoint> checkpoint;

  experiments::CompressionControl control() {
    experiments::CompressionControl c;
    c.stop_requested = [this](const dem::System<2>& system) { return system.step_count() >= step; };
    c.on_interrupt = [this](const CompressionCheckpoint& at, const dem::System<2>& system) {
      checkpoint = at;
      dem::write_snapshot(snapshot, system, scene.system);
    };
    return c;
  }
};

// The reduced scene run once, uninterrupted, for every test here.
const CompressionResult& uninterrupted_run() {
  static const CompressionResult whole =
      experiments::run_compression(experiments::load_compression_scene(reduced_scene));
  return whole;
}

std::uint64_t last_step_of(const CompressionResult& r, const std::string& stage) {
  std::uint64_t step = 0;
  for (const CompressionRecord& record : r.records) {
    if (record.stage == stage) step = record.step;
  }
  return step;
}

} // namespace

TEST_CASE("a compression run interrupted and resumed from its snapshot is the uninterrupted run", "[experiments][compression]") {
  const experiments::CompressionScene scene = experiments::load_compression_scene(reduced_scene);
  const CompressionResult& whole = uninterrupted_run();
  REQUIRE_FALSE(whole.interrupted);
  const std::uint64_t compressed = last_step_of(whole, "isotropic_compression");
  const std::uint64_t relaxed = last_step_of(whole, "relaxation");
  const std::uint64_t end = whole.records.back().step;
  const ScratchFolder scratch("compression-resume");

  struct Case {
    const char* label;
    std::uint64_t step;
    std::size_t lowest_stage; // 0 isotropic compression, 1 relaxation, 2.. stops of the path
    std::size_t highest_stage;
  };
  for (const Case& c : {Case{"isotropic compression", compressed / 2, 0, 0},
                        Case{"relaxation", (compressed + relaxed) / 2, 1, 1},
                        Case{"first load", relaxed + (end - relaxed) / 8, 2, 3},
                        Case{"unloading or reloading", relaxed + (end - relaxed) / 2, 4, 5}}) {
    INFO(c.label << ", step " << c.step);
    Interruption stop{c.step, scratch / "interrupted.h5", scene, std::nullopt};
    const CompressionResult first = experiments::run_compression(scene, {}, {}, stop.control());
    REQUIRE(first.interrupted);
    REQUIRE(stop.checkpoint.has_value());
    CHECK(first.fits.empty());
    CHECK(stop.checkpoint->stage >= c.lowest_stage);
    CHECK(stop.checkpoint->stage <= c.highest_stage);

    const dem::Snapshot<2> snapshot = dem::read_snapshot<2>(stop.snapshot);
    CHECK(snapshot.state.step >= c.step);
    CHECK(snapshot.state.step < c.step + 1000); // stopped at the next progress report
    require_same_result(whole, experiments::resume_compression(scene, *stop.checkpoint, snapshot));
  }
}

TEST_CASE("a resumed compression run can be interrupted and resumed again", "[experiments][compression]") {
  const experiments::CompressionScene scene = experiments::load_compression_scene(reduced_scene);
  const CompressionResult& whole = uninterrupted_run();
  const std::uint64_t end = whole.records.back().step;
  const ScratchFolder scratch("compression-resume-twice");

  Interruption early{end / 4, scratch / "first.h5", scene, std::nullopt};
  REQUIRE(experiments::run_compression(scene, {}, {}, early.control()).interrupted);
  Interruption late{3 * end / 4, scratch / "second.h5", scene, std::nullopt};
  const CompressionResult middle = experiments::resume_compression(scene, *early.checkpoint,
                                                                   dem::read_snapshot<2>(early.snapshot), {}, {},
                                                                   late.control());
  REQUIRE(middle.interrupted);
  REQUIRE(late.checkpoint->stage >= early.checkpoint->stage);
  require_same_result(whole, experiments::resume_compression(scene, *late.checkpoint, dem::read_snapshot<2>(late.snapshot)));
}

TEST_CASE("a checkpoint that does not fit the scene is refused", "[experiments][compression]") {
  const experiments::CompressionScene scene = experiments::load_compression_scene(reduced_scene);
  const ScratchFolder scratch("compression-resume-bad");
  Interruption stop{1000, scratch / "interrupted.h5", scene, std::nullopt};
  REQUIRE(experiments::run_compression(scene, {}, {}, stop.control()).interrupted);
  CompressionCheckpoint beyond = *stop.checkpoint;
  beyond.stage = 99;
  const dem::Snapshot<2> snapshot = dem::read_snapshot<2>(stop.snapshot);
  CHECK_THROWS_WITH(experiments::resume_compression(scene, beyond, snapshot),
                    Catch::Contains("stage 99") && Catch::Contains("does not fit"));
  CompressionCheckpoint on_path_without_preparation = *stop.checkpoint;
  on_path_without_preparation.stage = 2;
  CHECK_THROWS_WITH(experiments::resume_compression(scene, on_path_without_preparation, snapshot),
                    Catch::Contains("does not fit"));
}

TEST_CASE("a periodic checkpoint lets a run that died after it go on as the uninterrupted run",
          "[experiments][compression]") {
  // The checkpoint is taken and the run goes on (to stand for one killed with -9 later on); the
  // resume from the checkpoint alone must still give the uninterrupted run.
  const experiments::CompressionScene scene = experiments::load_compression_scene(reduced_scene);
  const CompressionResult& whole = uninterrupted_run();
  const std::uint64_t end = whole.records.back().step;
  const ScratchFolder scratch("compression-periodic-checkpoint");
  std::optional<CompressionCheckpoint> saved;
  std::uint64_t checkpoints = 0;
  experiments::CompressionControl control;
  control.checkpoint_due = [&](const dem::System<2>& system) { return system.step_count() >= (checkpoints + 1) * end / 3; };
  control.on_checkpoint = [&](const CompressionCheckpoint& at, const dem::System<2>& system) {
    ++checkpoints;
    if (checkpoints == 2) { // the second: on the oedometer path, as the first is in preparation or near it
      saved = at;
      dem::write_snapshot(scratch / "periodic.h5", system, scene.system);
    }
  };
  const CompressionResult checkpointed = experiments::run_compression(scene, {}, {}, control);
  CHECK(checkpoints >= 2);
  require_same_result(whole, checkpointed); // taking checkpoints changes nothing
  REQUIRE(saved.has_value());
  require_same_result(whole, experiments::resume_compression(scene, *saved, dem::read_snapshot<2>(scratch / "periodic.h5")));
}
