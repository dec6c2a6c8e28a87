// benderlab dem SCENE.toml... --output DIR: runs DEM scene files (docs/scene-format.md) and writes
// per scene DIR/<stem>.csv (time, energies; for two spheres also their overlap and normal force),
// then plots that overlay every scene: elastic_energy.png (thesis Figures B2, B4) and, for
// two-sphere scenes, force_overlap.png (B1, B3) with force_overlap_gap.png, the same before contact,
// where the Coulombian ramp is visible next to forces of kn * overlap.
#include "atomic_file.hpp"
#include "json_text.hpp"
#include "command.hpp"
#include "configuration_plot.hpp"
#include "progress_bar.hpp"
#include "xy_plot.hpp"

#include "benderlab/experiments/dem_recording.hpp"
#include "benderlab/experiments/dem_scene.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

namespace benderlab::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

struct DemArgs {
  std::vector<std::string> scenes;
  std::string output;
  bool json_output = false;
};

struct SceneRun {
  experiments::DemScene scene;
  experiments::DemRecording recording;
  std::string stem;
};

// A progress bar only for runs long enough to wonder about (10^7 sphere-steps: seconds for a
// packing of rods); short runs such as the Appendix B pairs would only fill the log.
constexpr double progress_from_sphere_steps = 1e7;

std::size_t sphere_count(const experiments::DemScene& scene) {
  return std::visit([](const auto& state) { return state.particles.size(); }, scene.state);
}

experiments::DemRecording run_with_progress(const experiments::DemScene& scene, const std::string& label) {
  std::unique_ptr<ProgressBar> bar;
  std::uint64_t reported = 0;
  const auto progress = [&](std::uint64_t done, std::uint64_t total) {
    if (!bar) {
      if (static_cast<double>(total) * static_cast<double>(sphere_count(scene)) < progress_from_sphere_steps) return;
      bar = std::make_unique<ProgressBar>(label, total);
    }
    bar->advance(done - reported);
    reported = done;
  };
  experiments::DemRecording recording = experiments::record_dem_run(scene, progress);
  if (bar) bar->finish();
  return recording;
}

std::vector<fs::path> write_plots(const std::vector<SceneRun>& runs, const fs::path& dir) {
  std::vector<XySeries> energy, force, force_gap;
  for (const SceneRun& run : runs) {
    XySeries e{run.stem, {}, {}}, f{run.stem, {}, {}}, gap{run.stem, {}, {}};
    for (const auto& s : run.recording.samples) {
      e.x.push_back(s.time_s), e.y.push_back(s.energies.elastic_j());
      if (!run.recording.two_spheres) continue;
      f.x.push_back(s.overlap_m), f.y.push_back(s.normal_force_n);
      if (s.overlap_m <= 0.0) gap.x.push_back(s.overlap_m), gap.y.push_back(s.normal_force_n);
    }
    energy.push_back(std::move(e));
    if (run.recording.two_spheres) force.push_back(std::move(f)), force_gap.push_back(std::move(gap));
  }
  std::vector<fs::path> written{dir / "elastic_energy.png"};
  write_xy_plot({"elastic energy (contact springs + Coulombian + bonds)", "time (s)", "elastic energy (J)", energy},
                written.back());
  if (!force.empty()) {
    const std::string y = "normal force on sphere 1 (N), > 0 repulsive";
    written.push_back(dir / "force_overlap.png");
    write_xy_plot({"normal force against overlap, spheres 0 and 1", "overlap (m), < 0 a gap", y, force},
                  written.back());
    written.push_back(dir / "force_overlap_gap.png");
    write_xy_plot({"the same before contact (overlap <= 0): the Coulombian ramp", "overlap (m), < 0 a gap", y,
                   force_gap},
                  written.back());
  }
  return written;
}

json optional_json(const std::optional<double>& v) { return v ? json(*v) : json(); }

json run_json(const SceneRun& run, const fs::path& csv) {
  const auto& r = run.recording;
  return {{"file", run.scene.file.string()},
          {"title", run.scene.title},
          {"csv", csv.string()},
          {"dimension", run.scene.run.dimension},
          {"spheres", sphere_count(run.scene)},
          {"time_step_s", r.time_step_s},
          {"stiffest_interaction", r.stiffest_interaction},
          {"steps", r.steps},
          {"duration_s", r.samples.back().time_s},
          {"samples", r.samples.size()},
          {"contact_start_s", optional_json(r.contact_start_s)},
          {"contact_end_s", optional_json(r.contact_end_s)},
          {"largest_overlap_m", r.two_spheres ? json(r.largest_overlap_m) : json()},
          {"total_energy_start_j", r.samples.front().energies.total_j()},
          {"total_energy_end_j", r.samples.back().energies.total_j()}};
}

std::string run_text(const SceneRun& run) {
  const auto& r = run.recording;
  std::string text = fmt::format("{}: {} spheres, {} steps of {:.4g} s", run.stem, sphere_count(run.scene), r.steps,
                                 r.time_step_s);
  if (r.two_spheres) {
    const auto time = [](const std::optional<double>& t) { return t ? fmt::format("{:.6f} s", *t) : "-"; };
    text += fmt::format("; contact {} .. {}, largest overlap {:.4g} m", time(r.contact_start_s),
                        time(r.contact_end_s), r.largest_overlap_m);
  }
  return text + fmt::format("; total energy {:.6g} J -> {:.6g} J\n", r.samples.front().energies.total_j(),
                            r.samples.back().energies.total_j());
}

int run_dem(const DemArgs& a) {
  std::set<std::string> stems;
  for (const auto& file : a.scenes) {
    if (!stems.insert(fs::path(file).stem().string()).second) {
      throw UsageError("two scenes are named '" + fs::path(file).stem().string() + "': their CSV files would collide");
    }
  }
  // Every scene is read and run before anything is written, so a bad scene leaves no output.
  std::vector<SceneRun> runs;
  for (const auto& file : a.scenes) {
    SceneRun run{experiments::load_dem_scene(file), {}, fs::path(file).stem().string()};
    runs.push_back(std::move(run));
  }
  for (SceneRun& run : runs) run.recording = run_with_progress(run.scene, run.stem);

  const fs::path dir(a.output);
  fs::create_directories(dir);
  json scenes = json::array();
  std::string text;
  for (const SceneRun& run : runs) {
    const fs::path csv = dir / (run.stem + ".csv");
    write_file_atomically(csv, experiments::recording_csv(run.recording));
    scenes.push_back(run_json(run, csv));
    text += run_text(run);
  }
  std::vector<fs::path> pngs = write_plots(runs, dir);
  for (const SceneRun& run : runs) {
    // Pseudo-2-D scenes also get a picture of their last state.
    if (const auto* state = std::get_if<dem::SceneState<2>>(&run.recording.final_state);
        state && run.scene.run.dimension == 2) {
      const dem::System<2> last(*state, run.scene.run.system);
      pngs.push_back(dir / (run.stem + "_configuration.png"));
      write_configuration_plot(last, run.scene.title + " at the end of the run", pngs.back());
    }
  }
  json plots = json::array();
  for (const fs::path& png : pngs) {
    plots.push_back(png.string());
    text += "wrote " + png.string() + "\n";
  }
  if (a.json_output) {
    std::cout << json_text(json{{"scenes", scenes}, {"plots", plots}}) << "\n";
  } else {
    std::cout << text;
  }
  return 0;
}

} // namespace

Command dem_command() {
  return {"dem", "Run DEM scene files (TOML): energies, two-sphere force-overlap, plots (thesis Appendix B)",
          [](CLI::App& sub) -> Action {
            auto a = std::make_shared<DemArgs>();
            sub.add_option("scenes", a->scenes, "Scene files (docs/scene-format.md, experiments/appendix_b/*.toml)")
                ->required()
                ->check(CLI::ExistingFile);
            sub.add_option("--output", a->output, "Folder for <scene>.csv and the plots (created if missing)")
                ->required();
            sub.add_flag("--json", a->json_output, "Print one JSON object on stdout");
            return [a] { return run_dem(*a); };
          }};
}

} // namespace benderlab::cli
