// benderlab compress stopped part-way (--stop-after-steps, Ctrl-C, kill -9 after a periodic
// checkpoint) and gone on with --resume: the curve is the uninterrupted run's, byte for byte; a
// changed scene, a damaged or swapped snapshot, or a folder without a checkpoint is refused with the
// file named.
#include <catch2/catch.hpp>

#include "run_cli.hpp"
#include "scratch_folder.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

const std::string reduced_scene = std::string(BENDERLAB_SOURCE_DIR) + "/experiments/compression/reduced_water_ph4.toml";

std::string text_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string compress(const fs::path& scene, const fs::path& out) {
  return "compress " + in_quotes(scene) + " --output " + in_quotes(out);
}

} // namespace

TEST_CASE("compress stopped by --stop-after-steps and resumed writes the uninterrupted curve", "[cli][compress]") {
  const ScratchFolder scratch("compress-resume");
  const CliResult whole = run_cli(compress(reduced_scene, scratch / "whole") + " --json");
  REQUIRE(whole.exit_code == 0);
  const auto whole_doc = nlohmann::json::parse(whole.out);
  const auto steps = whole_doc["steps"].get<std::uint64_t>();

  const fs::path out = scratch / "split";
  const CliResult first = run_cli(compress(reduced_scene, out) + " --json --stop-after-steps " + std::to_string(steps / 2));
  INFO(first.err);
  REQUIRE(first.exit_code == 0);
  const auto first_doc = nlohmann::json::parse(first.out);
  CHECK(first_doc["interrupted"] == true);
  CHECK(first_doc["steps"].get<std::uint64_t>() >= steps / 2);
  CHECK(first.err.find("--resume") != std::string::npos);
  CHECK(fs::exists(out / "checkpoint.json"));
  CHECK(fs::exists(out / "checkpoint_a.h5"));
  CHECK_FALSE(fs::exists(out / "e_log_stress.png")); // only a finished run has the curve plot

  const CliResult second = run_cli(compress(reduced_scene, out) + " --json --resume");
  INFO(second.err);
  REQUIRE(second.exit_code == 0);
  const auto second_doc = nlohmann::json::parse(second.out);
  CHECK(second_doc["interrupted"] == false);
  CHECK(second_doc["resumed_at_step"] == first_doc["steps"]);
  CHECK(second_doc["fits"] == whole_doc["fits"]);
  CHECK(second_doc["milestones"].size() == whole_doc["milestones"].size());
  CHECK(text_of(out / "curve.csv") == text_of(scratch / "whole" / "curve.csv"));
  CHECK(text_of(out / "snapshot_load_2_80kPa.h5").size() == text_of(scratch / "whole" / "snapshot_load_2_80kPa.h5").size());
  CHECK_FALSE(fs::exists(out / "checkpoint.json")); // finished: nothing left to resume
  CHECK_FALSE(fs::exists(out / "checkpoint_a.h5"));
  CHECK_FALSE(fs::exists(out / "checkpoint_b.h5"));
}

TEST_CASE("compress --resume refuses a folder without a checkpoint and a changed scene", "[cli][compress]") {
  const ScratchFolder scratch("compress-resume-bad");
  const CliResult nothing = run_cli(compress(reduced_scene, scratch / "empty") + " --resume");
  CHECK(nothing.exit_code == 1);
  CHECK(nothing.err.find("checkpoint.json") != std::string::npos);

  const fs::path scene = scratch / "scene.toml";
  fs::copy_file(reduced_scene, scene);
  const fs::path out = scratch / "out";
  REQUIRE(run_cli(compress(scene, out) + " --stop-after-steps 2000").exit_code == 0);
  std::ofstream(scene, std::ios::app) << "# an edit after the interruption\n";
  const CliResult changed = run_cli(compress(scene, out) + " --resume");
  CHECK(changed.exit_code == 1);
  INFO(changed.err);
  CHECK(changed.err.find("scene.toml: the scene has changed") != std::string::npos);
  CHECK(fs::exists(out / "checkpoint.json")); // the checkpoint is kept for the original scene
}

TEST_CASE("compress stops cleanly on Ctrl-C with a checkpoint that --resume takes", "[cli][compress]") {
  // A 60-rod scene runs for minutes, so SIGINT after two seconds arrives mid-run.
  const ScratchFolder scratch("compress-sigint");
  const std::string scene = std::string(BENDERLAB_SOURCE_DIR) + "/experiments/chapter4/water_ph4.toml";
  const fs::path out = scratch / "out";
  const fs::path json_out = scratch / "stdout.json";
  const std::string command = "'" + std::string(BENDERLAB_CLI) + "' " + compress(scene, out) + " --json >" +
                              in_quotes(json_out) + " 2>/dev/null </dev/null & pid=$!; sleep 2; kill -INT $pid; wait $pid";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130); // 128 + SIGINT, as a shell reports a program stopped by Ctrl-C
  REQUIRE(fs::exists(out / "checkpoint.json"));
  const auto doc = nlohmann::json::parse(text_of(json_out));
  CHECK(doc["interrupted"] == true);
  const auto at = doc["steps"].get<std::uint64_t>();

  const CliResult resumed = run_cli(compress(scene, out) + " --json --resume --stop-after-steps " + std::to_string(at + 1));
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  const auto again = nlohmann::json::parse(resumed.out);
  CHECK(again["resumed_at_step"] == at);
  CHECK(again["steps"].get<std::uint64_t>() > at);
  CHECK(again["interrupted"] == true);
}

TEST_CASE("compress killed with -9 goes on from its last periodic checkpoint; a damaged snapshot is refused",
          "[cli][compress]") {
  // A checkpoint every 0.3 s of a 60-rod run of minutes; SIGKILL (no handler runs) after 2.5 s.
  const ScratchFolder scratch("compress-sigkill");
  const std::string scene = std::string(BENDERLAB_SOURCE_DIR) + "/experiments/chapter4/water_ph4.toml";
  const fs::path out = scratch / "out";
  // (the braces' 2>/dev/null keeps the shell's own "Killed" out of the test log)
  const std::string command = "{ '" + std::string(BENDERLAB_CLI) + "' " + compress(scene, out) +
                              " --checkpoint-every 0.3 >/dev/null 2>&1 </dev/null & pid=$!; sleep 2.5; kill -KILL $pid; "
                              "wait $pid; } 2>/dev/null";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 128 + 9);
  REQUIRE(fs::exists(out / "checkpoint.json"));
  // One snapshot is named; the other was removed once the JSON naming the newer was complete, or
  // is a later one that the kill cut short (never named, so never read).
  const auto named = nlohmann::json::parse(text_of(out / "checkpoint.json")).at("snapshot").get<std::string>();
  REQUIRE(fs::exists(out / named));

  const fs::path copy = scratch / "copy";
  fs::copy(out, copy);
  const CliResult resumed = run_cli(compress(scene, out) + " --json --resume --stop-after-steps 1");
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  const auto doc = nlohmann::json::parse(resumed.out);
  CHECK(doc["resumed_at_step"].get<std::uint64_t>() > 0);
  CHECK(doc["interrupted"] == true);

  // One flipped bit in the copy's snapshot: refused, naming the file and the checksum.
  {
    std::fstream f(copy / named, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(-100, std::ios::end);
    char byte = 0;
    f.read(&byte, 1);
    byte = static_cast<char>(byte ^ 0x10);
    f.seekp(-100, std::ios::end);
    f.write(&byte, 1);
  }
  const CliResult damaged = run_cli(compress(scene, copy) + " --resume");
  CHECK(damaged.exit_code == 1);
  CHECK_THAT(damaged.err, Catch::Contains(named) && Catch::Contains("checksum"));
}
