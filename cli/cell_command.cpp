// benderlab cell SCENE.toml... --output DIR: periodic cells of spheres (docs/periodic-cell.md,
// thesis Appendix B 8.2): each scene's gas is compressed isotropically at a strain rate to the
// spring-energy target, relaxed and compressed one-dimensionally in z. Writes per scene
// DIR/<stem>.csv (the records) and snapshots <stem>_prepared.h5 / <stem>_compressed.h5 (with their
// XDMF files), then plots that overlay the scenes as the thesis does: coordination.png (Figure
// B7), spring_energy.png (B8), void_ratio_energy.png (B9) and vertical_stress.png.
#include "atomic_file.hpp"
#include "json_text.hpp"
#include "command.hpp"
#include "progress_bar.hpp"
#include "xy_plot.hpp"

#include "benderlab/dem/snapshot.hpp"
#include "benderlab/experiments/cell_run.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <set>

namespace benderlab::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using experiments::CellRecord;

struct CellArgs {
  std::vector<std::string> scenes;
  std::string output;
  bool json_output = false;
};

struct CellRun {
  experiments::CellScene scene;
  std::string stem;
  experiments::CellResult result;
  double run_time_s = 0.0;
  std::vector<fs::path> files;
};

std::string records_csv(const std::vector<CellRecord>& records) {
  std::string csv = "stage,step,time_s,void_ratio,stress_xx_pa,stress_yy_pa,stress_zz_pa,spring_energy_j,"
                    "coulomb_energy_j,kinetic_energy_j,contacts_per_sphere,long_range_per_sphere\n";
  for (const CellRecord& r : records) {
    const dem::CellState& s = r.state;
    csv += fmt::format("{},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n",
                       r.stage, r.step, r.time_s, s.void_ratio, s.stress_pa(0, 0), s.stress_pa(1, 1),
                       s.stress_pa(2, 2), s.spring_energy_j, s.coulomb_energy_j, s.kinetic_energy_j,
                       s.contacts_per_sphere, s.long_range_per_sphere);
  }
  return csv;
}

using RecordValue = std::function<double(const CellRecord&)>;

// One series per scene of y against x over the records that `keep` accepts.
std::vector<XySeries> overlay(const std::vector<CellRun>& runs, const RecordValue& x, const RecordValue& y,
                              const std::function<bool(const CellRecord&)>& keep) {
  std::vector<XySeries> series;
  for (const CellRun& run : runs) {
    XySeries s{run.stem, {}, {}};
    for (const CellRecord& r : run.result.records) {
      if (!keep(r)) continue;
      s.x.push_back(x(r));
      s.y.push_back(y(r));
    }
    series.push_back(std::move(s));
  }
  return series;
}

std::vector<fs::path> write_plots(const std::vector<CellRun>& runs, const fs::path& dir) {
  const auto all = [](const CellRecord&) { return true; };
  const auto oedometer = [](const CellRecord& r) { return r.stage == "oedometer" || r.stage == "relaxation"; };
  const RecordValue time = [](const CellRecord& r) { return r.time_s; };
  const RecordValue spring = [](const CellRecord& r) { return r.state.spring_energy_j; };
  const RecordValue void_ratio = [](const CellRecord& r) { return r.state.void_ratio; };
  std::vector<fs::path> written{dir / "coordination.png", dir / "spring_energy.png", dir / "void_ratio_energy.png",
                                dir / "vertical_stress.png"};
  write_xy_plot({"coordination number (Figure B7)", "time (s)", "mechanical contacts per sphere",
                 overlay(runs, time, [](const CellRecord& r) { return r.state.contacts_per_sphere; }, all)},
                written[0]);
  write_xy_plot({"spring energy, preparation and relaxation (Figure B8)", "time (s)", "contact spring energy (J)",
                 overlay(runs, time, spring, [](const CellRecord& r) { return r.stage != "oedometer"; })},
                written[1]);
  write_xy_plot({"1-D compression: void ratio against spring energy (Figure B9)", "contact spring energy (J)",
                 "void ratio e", overlay(runs, spring, void_ratio, oedometer)},
                written[2]);
  write_xy_plot({"1-D compression: void ratio against vertical stress", "vertical stress sigma_zz (Pa)",
                 "void ratio e",
                 overlay(runs, [](const CellRecord& r) { return r.state.stress_pa(2, 2); }, void_ratio, oedometer)},
                written[3]);
  return written;
}

json state_json(const dem::CellState& s) {
  return {{"void_ratio", s.void_ratio},
          {"stress_xx_pa", s.stress_pa(0, 0)},
          {"stress_yy_pa", s.stress_pa(1, 1)},
          {"stress_zz_pa", s.stress_pa(2, 2)},
          {"spring_energy_j", s.spring_energy_j},
          {"coulomb_energy_j", s.coulomb_energy_j},
          {"kinetic_energy_j", s.kinetic_energy_j},
          {"contacts_per_sphere", s.contacts_per_sphere},
          {"long_range_per_sphere", s.long_range_per_sphere}};
}

json stage_json(const dem::CellReport& r) { return {{"steps", r.steps}, {"why", r.why}, {"end", state_json(r.state)}}; }

json run_json(const CellRun& run) {
  json files = json::array();
  for (const fs::path& f : run.files) files.push_back(f.string());
  return {{"file", run.scene.file.string()},
          {"title", run.scene.title},
          {"spheres", run.scene.cell.sphere_count},
          {"time_step_s", run.result.time_step_s},
          {"run_time_s", run.run_time_s},
          {"gas", state_json(run.result.records.front().state)},
          {"isotropic_compression", stage_json(run.result.isotropic)},
          {"relaxation", stage_json(run.result.relaxation)},
          {"oedometer", stage_json(run.result.oedometer)},
          {"files", files}};
}

std::string run_text(const CellRun& run) {
  const experiments::CellResult& r = run.result;
  const dem::CellState& prepared = r.relaxation.state;
  const dem::CellState& end = r.oedometer.state;
  return fmt::format("{}: {} spheres, dt {:.4g} s, {:.1f} s\n"
                     "  transition after {} steps: e {:.4f}, {:.2f} contacts per sphere\n"
                     "  {} after {} steps: e {:.4f}, {:.2f} contacts and {:.2f} long-range per sphere, "
                     "spring energy {:.5g} J, mean stress {:.5g} Pa\n"
                     "  1-D compression, {}: e {:.4f}, sigma_zz {:.5g} Pa, sigma_xx {:.5g} Pa, spring energy {:.5g} J\n",
                     run.stem, run.scene.cell.sphere_count, r.time_step_s, run.run_time_s, r.isotropic.steps,
                     r.isotropic.state.void_ratio, r.isotropic.state.contacts_per_sphere,
                     r.relaxation.stop == dem::StageStop::unloaded ? "relaxed to an unloaded packing" : "relaxed",
                     r.relaxation.steps,
                     prepared.void_ratio, prepared.contacts_per_sphere, prepared.long_range_per_sphere,
                     prepared.spring_energy_j, prepared.stress_pa.trace() / 3.0, r.oedometer.why, end.void_ratio,
                     end.stress_pa(2, 2), end.stress_pa(0, 0), end.spring_energy_j);
}

int run_cell(const CellArgs& a) {
  std::set<std::string> stems;
  std::vector<CellRun> runs;
  // Every scene is read before anything runs, so a bad scene costs no time.
  for (const auto& file : a.scenes) {
    const std::string stem = fs::path(file).stem().string();
    if (!stems.insert(stem).second) throw UsageError("two scenes are named '" + stem + "': their files would collide");
    runs.push_back({experiments::load_cell_scene(file), stem, {}, 0.0, {}});
  }
  const fs::path dir(a.output);
  fs::create_directories(dir);
  for (CellRun& run : runs) {
    StageBars bars;
    const auto progress = [&](const std::string& stage, double f) { bars.update(run.stem + " " + stage, f); };
    const auto keep = [&](const std::string& name, const dem::System<3>& system) {
      const fs::path snapshot = dir / (run.stem + "_" + name + ".h5");
      dem::write_snapshot(snapshot, system, run.scene.system);
      run.files.push_back(snapshot);
      run.files.push_back(fs::path(snapshot).concat(".xdmf"));
    };
    const auto started = std::chrono::steady_clock::now();
    run.result = experiments::run_cell(run.scene, progress, keep);
    bars.finish();
    run.run_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    run.files.push_back(dir / (run.stem + ".csv"));
    write_file_atomically(run.files.back(), records_csv(run.result.records));
  }
  const std::vector<fs::path> plots = write_plots(runs, dir);
  json scenes = json::array();
  std::string text;
  for (const CellRun& run : runs) {
    scenes.push_back(run_json(run));
    text += run_text(run);
    for (const fs::path& f : run.files) text += "wrote " + f.string() + "\n";
  }
  json plot_list = json::array();
  for (const fs::path& png : plots) {
    plot_list.push_back(png.string());
    text += "wrote " + png.string() + "\n";
  }
  if (a.json_output) {
    std::cout << json_text(json{{"scenes", scenes}, {"plots", plot_list}}) << "\n";
  } else {
    std::cout << text;
  }
  return 0;
}

} // namespace

Command cell_command() {
  return {"cell",
          "Periodic cells of spheres: isotropic compression at a strain rate, relaxation, 1-D compression "
          "(thesis Appendix B 8.2)",
          [](CLI::App& sub) -> Action {
            auto a = std::make_shared<CellArgs>();
            sub.add_option("scenes", a->scenes, "Cell scenes (docs/scene-format.md, experiments/periodic_cell/)")
                ->required()
                ->check(CLI::ExistingFile);
            sub.add_option("--output", a->output, "Folder for <scene>.csv, the snapshots and the plots (created if missing)")
                ->required();
            sub.add_flag("--json", a->json_output, "Print one JSON object on stdout");
            return [a] { return run_cell(*a); };
          }};
}

} // namespace benderlab::cli
