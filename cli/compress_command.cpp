// benderlab compress SCENE.toml --output DIR: prepares a pseudo-2-D clay specimen and compresses
// it one-dimensionally along the scene's path (thesis 3.4-3.5, Figures 3.7-3.17; the scene format
// is docs/scene-format.md, "Compression scenes"). Writes DIR/curve.csv, DIR/e_log_stress.png,
// configuration pictures at the end of preparation and of every leg, snapshots at those states
// and at the hold points, and a summary (e0, Cc / Cs per leg) on stdout. A checkpoint every
// --checkpoint-every seconds, and Ctrl-C (or SIGTERM, or --stop-after-steps) stops it with one:
// --resume goes on from the last (compression_checkpoint_file.hpp). --prepared SNAPSHOT
// skips the preparation and runs the path on the specimen an earlier run prepared.
#include "atomic_file.hpp"
#include "json_text.hpp"
#include "command.hpp"
#include "compression_checkpoint_file.hpp"
#include "configuration_plot.hpp"
#include "interrupt_request.hpp"
#include "progress_bar.hpp"
#include "xy_plot.hpp"

#include "benderlab/dem/snapshot.hpp"
#include "benderlab/experiments/compression_run.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace benderlab::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using experiments::CompressionRecord;
using experiments::LegDirection;
using experiments::MilestoneKind;

struct CompressArgs {
  std::string scene;
  std::string output;
  bool json_output = false;
  bool resume = false;
  std::string prepared; // an earlier run's snapshot_preparation.h5, or empty
  std::uint64_t stop_after_steps = 0; // 0: run to the end
  std::optional<std::uint64_t> seed;  // replaces the scene's [specimen] seed
  double checkpoint_every_s = 300.0;  // 0: checkpoints only when stopped
};

std::string curve_csv(const std::vector<CompressionRecord>& records) {
  std::string csv =
      "stage,step,time_s,void_ratio,top_stress_pa,bottom_stress_pa,vertical_stress_pa,horizontal_stress_pa,"
      "average_stress_zz_pa,average_stress_xx_pa,mechanical_contacts_per_rod,long_range_interactions_per_rod,"
      "edge_to_face_contacts,kinetic_j,elastic_j\n";
  for (const CompressionRecord& r : records) {
    csv += fmt::format("{},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{},{:.10g},{:.10g}\n",
                       r.stage, r.step, r.time_s, r.void_ratio, r.top_stress_pa, r.bottom_stress_pa,
                       r.vertical_stress_pa, r.horizontal_stress_pa, r.average_stress_zz_pa, r.average_stress_xx_pa,
                       r.mechanical_per_rod, r.long_range_per_rod, r.edge_to_face_contacts, r.kinetic_j,
                       r.elastic_j);
  }
  return csv;
}

// One line per leg, each starting where the leg before it ended; stresses <= 0 have no logarithm.
void write_curve_plot(const experiments::CompressionScene& scene, const experiments::CompressionResult& result,
                      const fs::path& png) {
  std::vector<XySeries> series;
  std::size_t start = result.milestones.front().record; // the end of preparation
  for (std::size_t k = 0; k < scene.path.size(); ++k) {
    XySeries leg{experiments::leg_name(scene.path, k), {}, {}};
    std::size_t last = start;
    for (std::size_t r = start; r < result.records.size(); ++r) {
      if (r > start && result.records[r].stage != leg.label) break;
      last = r;
      if (result.records[r].vertical_stress_pa <= 0.0) continue;
      leg.x.push_back(std::log10(result.records[r].vertical_stress_pa / 1e3));
      leg.y.push_back(result.records[r].void_ratio);
    }
    start = last;
    series.push_back(std::move(leg));
  }
  write_xy_plot({scene.title + ": e against log sigma'z", "log10(sigma'z / 1 kPa), sigma'z = mean of top and bottom wall",
                 "void ratio e", series},
                png);
}

const char* index_name(LegDirection d) { return d == LegDirection::load ? "Cc" : "Cs"; }

json fit_json(const experiments::LegFit& f) {
  return {{"leg", f.leg},
          {"index", index_name(f.direction)},
          {"value", f.fitted ? json(f.index) : json()},
          {"low_pa", f.low_pa},
          {"high_pa", f.high_pa},
          {"points", f.points},
          {"why_not", f.fitted ? json() : json(f.why_not)}};
}

std::string fit_text(const experiments::LegFit& f) {
  if (!f.fitted) return fmt::format("  {}: {} not fitted: {}\n", f.leg, index_name(f.direction), f.why_not);
  return fmt::format("  {}: {} = {:.4f} over sigma'z {:.4g} .. {:.4g} kPa ({} points)\n", f.leg,
                     index_name(f.direction), f.index, f.low_pa / 1e3, f.high_pa / 1e3, f.points);
}

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path snapshot_path(const fs::path& dir, const experiments::Milestone& m) {
  return dir / ("snapshot_" + m.name + ".h5");
}

fs::path configuration_path(const fs::path& dir, const experiments::Milestone& m) {
  return dir / ("configuration_" + m.name + ".png");
}

// The checkpoint in DIR, checked against the scene it must continue.
ResumableCheckpoint checkpoint_to_resume(const fs::path& dir, const experiments::CompressionScene& scene,
                                         const std::string& scene_text) {
  ResumableCheckpoint saved = read_checkpoint(dir);
  if (saved.file.scene_text != scene_text) {
    throw std::runtime_error(scene.file.string() + ": the scene has changed since the run in " + dir.string() +
                             " was interrupted; run it again without --resume (or restore the scene file)");
  }
  return saved;
}

json summary_json(const experiments::CompressionScene& scene, const experiments::CompressionResult& result,
                  const fs::path& dir, double run_time_s, const json& resumed_at_step, const json& prepared_from) {
  json milestones = json::array();
  json files = json::array();
  for (const experiments::Milestone& m : result.milestones) {
    const CompressionRecord& r = result.records[m.record];
    json entry{{"name", m.name}, {"step", r.step}, {"snapshot", snapshot_path(dir, m).string()}};
    files.push_back(snapshot_path(dir, m).string());
    if (m.kind != MilestoneKind::hold) {
      entry["configuration"] = configuration_path(dir, m).string();
      files.push_back(configuration_path(dir, m).string());
    }
    entry["void_ratio"] = r.void_ratio;
    entry["vertical_stress_pa"] = r.vertical_stress_pa;
    milestones.push_back(std::move(entry));
  }
  json fits = json::array();
  for (const auto& f : result.fits) fits.push_back(fit_json(f));
  files.push_back((dir / "curve.csv").string());
  if (!result.interrupted) files.push_back((dir / "e_log_stress.png").string());
  return {{"scene", scene.file.string()},
          {"title", scene.title},
          {"seed", scene.specimen.seed},
          {"time_step_s", result.time_step_s},
          {"steps", result.records.back().step},
          {"run_time_s", run_time_s},
          {"resumed_at_step", resumed_at_step},
          {"prepared_from", prepared_from},
          {"interrupted", result.interrupted},
          {"initial_void_ratio", result.initial_void_ratio},
          {"fits", fits},
          {"notes", result.notes},
          {"milestones", milestones},
          {"files", files}};
}

std::string summary_text(const experiments::CompressionScene& scene, const experiments::CompressionResult& result,
                         const json& summary, double run_time_s) {
  std::string text;
  if (!result.interrupted) {
    const std::string where = summary["prepared_from"].is_null()
                                  ? "after preparation"
                                  : "of the specimen prepared in " + summary["prepared_from"].get<std::string>();
    text = fmt::format("{}: e0 = {:.4f} {}; {} steps of {:.4g} s in {:.1f} s\n", scene.title,
                       result.initial_void_ratio, where, result.records.back().step, result.time_step_s, run_time_s);
  }
  for (const auto& f : result.fits) text += fit_text(f);
  for (const std::string& note : result.notes) text += "note: " + note + "\n";
  for (const json& f : summary["files"]) text += "wrote " + f.get<std::string>() + "\n";
  return text;
}

int run_compress(const CompressArgs& a) {
  // Read once: the text a checkpoint keeps (to refuse a changed scene on --resume) is the one run.
  const std::string scene_text = file_text(a.scene);
  experiments::CompressionScene scene = experiments::parse_compression_scene(scene_text, a.scene);
  if (a.seed) scene.specimen.seed = *a.seed;
  const fs::path dir(a.output);
  std::optional<ResumableCheckpoint> resumed;
  if (a.resume) resumed = checkpoint_to_resume(dir, scene, scene_text);
  std::optional<dem::Snapshot<2>> prepared;
  if (!a.prepared.empty()) {
    if (fs::weakly_canonical(a.prepared).parent_path() == fs::weakly_canonical(dir)) {
      throw std::runtime_error(a.prepared + ": the prepared specimen is in --output " + a.output +
                               ", whose files this run replaces; give another --output");
    }
    prepared = dem::read_snapshot<2>(a.prepared);
    experiments::check_prepared_specimen(scene, *prepared, a.prepared); // before anything is written
  }
  fs::create_directories(dir);
  if (!a.resume) remove_checkpoint(dir); // a checkpoint of an earlier run here would not fit this one

  // Snapshots and pictures are written as the run reaches them, so a long run that fails later
  // keeps what it had (each file under a temporary name, renamed when complete).
  const auto keep = [&](const experiments::Milestone& m, const dem::System<2>& system) {
    dem::write_snapshot(snapshot_path(dir, m), system, scene.system);
    if (m.kind != MilestoneKind::hold) write_configuration_plot(system, scene.title + ": " + m.name, configuration_path(dir, m));
  };
  const InterruptRequest interrupt;
  experiments::CompressionControl control;
  control.stop_requested = [&](const dem::System<2>& system) {
    return interrupt.requested() || (a.stop_after_steps > 0 && system.step_count() >= a.stop_after_steps);
  };
  std::uint64_t stopped_at_step = 0;
  CompressionCheckpointWriter checkpoints(dir, scene_text, scene.system);
  control.on_interrupt = [&](const experiments::CompressionCheckpoint& checkpoint, const dem::System<2>& system) {
    stopped_at_step = system.step_count();
    checkpoints.write(checkpoint, system);
  };
  // Every --checkpoint-every seconds of wall time, a checkpoint the run goes on from (a hard stop
  // then loses at most that much).
  auto last_checkpoint = std::chrono::steady_clock::now();
  if (a.checkpoint_every_s > 0.0) {
    control.checkpoint_due = [&](const dem::System<2>&) {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint).count() >=
             a.checkpoint_every_s;
    };
    control.on_checkpoint = [&](const experiments::CompressionCheckpoint& checkpoint, const dem::System<2>& system) {
      checkpoints.write(checkpoint, system);
      last_checkpoint = std::chrono::steady_clock::now();
    };
  }
  StageBars bars;
  const auto progress = [&](const std::string& stage, double f) { bars.update(stage, f); };
  const auto started = std::chrono::steady_clock::now();
  const experiments::CompressionResult result =
      resumed    ? experiments::resume_compression(scene, resumed->file.checkpoint, resumed->snapshot, progress, keep, control)
      : prepared ? experiments::compress_prepared(scene, *prepared, a.prepared, progress, keep, control)
                 : experiments::run_compression(scene, progress, keep, control);
  bars.finish();
  const double run_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  write_file_atomically(dir / "curve.csv", curve_csv(result.records));
  if (!result.interrupted) {
    write_curve_plot(scene, result, dir / "e_log_stress.png");
    remove_checkpoint(dir); // finished: nothing is left to resume
  }
  const json resumed_at_step = resumed ? json(resumed->snapshot.state.step) : json();
  // (null when resumed: --prepared and --resume exclude each other)
  const json prepared_from = prepared ? json(a.prepared) : json();
  json summary = summary_json(scene, result, dir, run_time_s, resumed_at_step, prepared_from);
  if (result.interrupted) {
    summary["steps"] = stopped_at_step;
    summary["checkpoint"] = checkpoint_json_path(dir).string();
    for (const fs::path& f : checkpoints.files()) summary["files"].push_back(f.string());
  }
  if (a.json_output) {
    std::cout << json_text(summary) << "\n";
  } else {
    std::cout << summary_text(scene, result, summary, run_time_s);
  }
  if (result.interrupted) {
    std::cerr << fmt::format("compress: stopped at step {} ({}); go on with: benderlab compress {} --output {} --resume\n",
                             stopped_at_step, interrupt.requested() ? "interrupted by signal " + std::to_string(interrupt.signal_number())
                                                   : "--stop-after-steps " + std::to_string(a.stop_after_steps),
                             a.scene, a.output);
    return interrupt.requested() ? 128 + interrupt.signal_number() : 0;
  }
  return 0;
}

} // namespace

Command compress_command() {
  return {"compress",
          "Prepare a clay specimen and compress it one-dimensionally: e-log sigma'z, Cc, Cs (thesis 3.4-3.5)",
          [](CLI::App& sub) -> Action {
            auto a = std::make_shared<CompressArgs>();
            sub.add_option("scene", a->scene, "Compression scene (docs/scene-format.md, experiments/compression/)")
                ->required()
                ->check(CLI::ExistingFile);
            sub.add_option("--output", a->output, "Folder for curve.csv, the pictures and snapshots (created if missing)")
                ->required();
            sub.add_flag("--json", a->json_output, "Print one JSON object on stdout");
            sub.add_flag("--resume", a->resume,
                         "Go on with the run in --output from its last checkpoint (written every --checkpoint-every, "
                         "and when Ctrl-C or --stop-after-steps stopped it): its checkpoint.json and snapshot");
            sub.add_option("--checkpoint-every", a->checkpoint_every_s,
                           "Seconds of wall time between checkpoints the run goes on from (0: only when stopped), "
                           "so that kill -9 or a reboot loses at most that much")
                ->capture_default_str()
                ->check(CLI::Range(0.0, 1e6));
            sub.add_option("--stop-after-steps", a->stop_after_steps,
                           "Stop as Ctrl-C does once the run has passed this time step (counted from the gas), "
                           "writing a checkpoint for --resume: splits a long run into sessions")
                ->check(CLI::PositiveNumber);
            sub.add_option("--prepared", a->prepared,
                           "Skip the preparation: run the path on this specimen, an earlier run's "
                           "snapshot_preparation.h5 of the same material (checked), e.g. the Chapter 3 specimen "
                           "for the Chapter 4 holds")
                ->check(CLI::ExistingFile)
                ->excludes("--resume");
            sub.add_option("--seed", a->seed,
                           "Place the gas with this seed instead of the scene's (an independent replicate of the "
                           "specimen; not with --resume or --prepared)")
                ->excludes("--resume")
                ->excludes("--prepared");
            return [a] { return run_compress(*a); };
          }};
}

} // namespace benderlab::cli
