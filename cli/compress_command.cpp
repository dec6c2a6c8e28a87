// benderlab compress SCENE.toml --output DIR: prepares a pseudo-2-D clay specimen and compresses
// it one-dimensionally along the scene's path (thesis 3.4-3.5, Figures 3.7-3.17; the scene format
// is docs/scene-format.md, "Compression scenes"). Writes DIR/curve.csv, DIR/e_log_stress.png,
// configuration pictures at the end of preparation and of every leg, snapshots at those states
// and at the hold points, and a summary (e0, Cc / Cs per leg) on stdout.
#include "atomic_file.hpp"
#include "command.hpp"
#include "configuration_plot.hpp"
#include "progress_bar.hpp"
#include "xy_plot.hpp"

#include "benderlab/dem/snapshot.hpp"
#include "benderlab/experiments/compression_run.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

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

int run_compress(const CompressArgs& a) {
  const experiments::CompressionScene scene = experiments::load_compression_scene(a.scene);
  const fs::path dir(a.output);
  fs::create_directories(dir);

  json milestones = json::array();
  std::vector<fs::path> written;
  // Snapshots and pictures are written as the run reaches them, so a long run that fails later
  // keeps what it had (each file under a temporary name, renamed when complete).
  const auto keep = [&](const experiments::Milestone& m, const dem::System<2>& system) {
    const fs::path snapshot = dir / ("snapshot_" + m.name + ".h5");
    dem::write_snapshot(snapshot, system, scene.system);
    written.push_back(snapshot);
    json entry{{"name", m.name}, {"step", system.step_count()}, {"snapshot", snapshot.string()}};
    if (m.kind != MilestoneKind::hold) {
      const fs::path png = dir / ("configuration_" + m.name + ".png");
      write_configuration_plot(system, scene.title + ": " + m.name, png);
      written.push_back(png);
      entry["configuration"] = png.string();
    }
    milestones.push_back(std::move(entry));
  };
  StageBars bars;
  const auto started = std::chrono::steady_clock::now();
  const experiments::CompressionResult result =
      experiments::run_compression(scene, [&](const std::string& stage, double f) { bars.update(stage, f); }, keep);
  bars.finish();
  const double run_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  const fs::path csv = dir / "curve.csv";
  write_file_atomically(csv, curve_csv(result.records));
  const fs::path plot = dir / "e_log_stress.png";
  write_curve_plot(scene, result, plot);
  written.push_back(csv);
  written.push_back(plot);

  for (std::size_t k = 0; k < result.milestones.size(); ++k) {
    const CompressionRecord& r = result.records[result.milestones[k].record];
    milestones[k]["void_ratio"] = r.void_ratio;
    milestones[k]["vertical_stress_pa"] = r.vertical_stress_pa;
  }
  if (a.json_output) {
    json fits = json::array();
    for (const auto& f : result.fits) fits.push_back(fit_json(f));
    json files = json::array();
    for (const fs::path& f : written) files.push_back(f.string());
    std::cout << json{{"scene", scene.file.string()},
                      {"title", scene.title},
                      {"time_step_s", result.time_step_s},
                      {"steps", result.records.back().step},
                      {"run_time_s", run_time_s},
                      {"initial_void_ratio", result.initial_void_ratio},
                      {"fits", fits},
                      {"milestones", milestones},
                      {"files", files}}
                     .dump(2)
              << "\n";
    return 0;
  }
  std::string text = fmt::format("{}: e0 = {:.4f} after preparation; {} steps of {:.4g} s in {:.1f} s\n",
                                 scene.title, result.initial_void_ratio, result.records.back().step,
                                 result.time_step_s, run_time_s);
  for (const auto& f : result.fits) text += fit_text(f);
  for (const fs::path& f : written) text += "wrote " + f.string() + "\n";
  std::cout << text;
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
            return [a] { return run_compress(*a); };
          }};
}

} // namespace benderlab::cli
