// benderlab run: the main job, a virtual bender-element test on a built-in scene (issue #21).
//   --scene clay (default): the laterally periodic water pH 4 specimen of
//     experiments/wave_specimens/water_ph4_tall.toml, as shipped (replicates 1-3, relaxed at the end
//     of their load to 20 kPa), or prepared in memory for another seed; plane shear wave, receiver
//     slabs one rod length thick, Vs0 from the dispersion with its interval: the three replicates
//     and their mean with the interval of the spread between specimens, or --seed N alone;
//   --scene square-lattice | hexagonal-lattice: the regular lattices whose Vs is known
//     analytically (docs/lattice-waves.md), in about a second.
#include "command.hpp"
#include "json_text.hpp"
#include "progress_bar.hpp"
#include "specimen_test_spec.hpp"

#include "benderlab/dem/snapshot.hpp"
#include "benderlab/experiments/compression_run.hpp"
#include "benderlab/experiments/compression_scene.hpp"
#include "benderlab/waves/lattice_bender_test.hpp"
#include "benderlab/waves/mean_field_stiffness.hpp"

#include <fmt/core.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

namespace benderlab::cli {
namespace {

namespace fs = std::filesystem;

struct RunArgs {
  std::string scene = "clay";
  std::string output = "benderlab-run";
  bool json = false;
  int lattice_rows = 160;
  int lattice_columns = 4;
  int threads = 2;
  std::optional<std::uint64_t> seed; // none: replicates 1-3, and their mean
  bool linearity_check = false;
  waves::SpecimenBenderSettings settings = main_job_settings();
  std::vector<const CLI::Option*> clay_only;    // given with a lattice scene: a usage error
  std::vector<const CLI::Option*> lattice_only; // given with the clay scene: a usage error

  // One rod length (10 um) per receiver slab; the record 4 crossings after the pulse: enough
  // frequency resolution for the long-wave fit on this column (docs/virtual-bender-test.md).
  static waves::SpecimenBenderSettings main_job_settings() {
    waves::SpecimenBenderSettings s;
    s.slab_thickness_m = 10e-6;
    s.travel_times = 4.0;
    return s;
  }
};

// The shipped specimens and their scene: BENDERLAB_WAVE_SPECIMENS when set, else the source tree's.
fs::path wave_specimens_dir() {
  const char* given = std::getenv("BENDERLAB_WAVE_SPECIMENS");
  return given ? fs::path(given) : fs::path(BENDERLAB_WAVE_SPECIMENS_DIR);
}

// The shipped replicate of this seed, or the scene prepared, loaded and relaxed in memory.
dem::Snapshot<2> main_specimen(std::uint64_t seed, std::vector<std::string>& notes) {
  const fs::path dir = wave_specimens_dir();
  const fs::path shipped = dir / fmt::format("water_ph4_tall_seed_{}.h5", seed);
  if (fs::exists(shipped)) {
    notes.push_back(fmt::format("specimen: {} (replicate {}, shipped; made by the commands in {})", shipped.string(),
                                seed, (dir / "water_ph4_tall.toml").string()));
    return dem::read_snapshot<2>(shipped);
  }
  experiments::CompressionScene scene = experiments::load_compression_scene(dir / "water_ph4_tall.toml");
  scene.specimen.seed = seed;
  std::optional<dem::Snapshot<2>> loaded;
  StageBars bars;
  experiments::run_compression(
      scene, [&](const std::string& stage, double f) { bars.update(stage, f); },
      [&](const experiments::Milestone& m, const dem::System<2>& system) {
        if (m.kind == experiments::MilestoneKind::load_end) loaded = dem::Snapshot<2>{system.state(), scene.system};
      });
  bars.finish();
  dem::System<2> specimen(loaded->state, loaded->settings);
  notes.push_back(fmt::format("specimen: {} prepared in memory with seed {} (no shipped replicate of it), {}",
                              (dir / "water_ph4_tall.toml").string(), seed, relax_for_test(specimen)));
  return {specimen.state(), loaded->settings};
}

VirtualTestSpec clay_spec(const RunArgs& a, std::uint64_t seed, const fs::path& output) {
  std::vector<std::string> notes;
  const dem::Snapshot<2> s = main_specimen(seed, notes);
  dem::SystemSettings system = s.settings;
  system.threads = a.threads;
  dem::System<2> specimen(s.state, system);
  notes.push_back(relax_for_test(specimen));
  // The fluid, water: density 1000 kg/m3, relative permittivity 80 (physics.md, Table 3.2).
  VirtualTestSpec spec = specimen_test_spec("water pH 4, tall laterally periodic specimen", specimen, system,
                                            a.settings, 1000.0, 80.0);
  spec.options.linearity_check = a.linearity_check;
  if (!a.linearity_check)
    notes.push_back("no linearity check (--linearity-check adds the half-amplitude run, one more DEM run)");
  spec.notes.insert(spec.notes.end(), notes.begin(), notes.end());
  spec.pictures = write_tested_configuration(specimen, spec.title, output.string());
  return spec;
}

VirtualTestSpec lattice_spec(waves::LatticeKind kind, const RunArgs& a) {
  waves::LatticeSettings settings = waves::clay_sphere_lattice(kind, a.lattice_rows);
  settings.columns = a.lattice_columns;
  const waves::LatticeBenderPlan plan = waves::plan_lattice_bender_test(settings, 4.0, a.lattice_rows);
  VirtualTestSpec spec;
  spec.title = a.scene;
  dem::SystemSettings threads;
  threads.threads = a.threads;
  spec.plan = waves::lattice_test_plan(plan, threads);
  spec.theory_vs_m_s = plan.theory_vs_m_s;
  const dem::System<2> system(plan.lattice.state, {});
  const double area = system.box().length_m().prod();
  spec.static_shear_modulus_pa = waves::mean_field_shear_stiffness(system, area, 2.0 * settings.radius_m).shear_modulus_pa;
  spec.notes = {fmt::format("{} x {} spheres (R = 0.5 um, 2605 kg/m3, kn = 1e3 N/m, kt = 2/7 kn), periodic along x, "
                            "contacts preloaded by 1e-3 R; row 0 driven, receivers every 1/20 of the height up to 3/4 of it "
                            "('output' the last)",
                            settings.columns, a.lattice_rows),
                "pulse: one sine cycle for L/lambda = 4 at the analytic long-wave speed, strain 5e-7; the pickers see the "
                "record until before the echo from the top wall returns, the dispersion eight times that"};
  return spec;
}

// The replicates 1-3, each tested and reported into OUT/replicate_N/, then their mean with the
// interval of the spread between specimens. Two tests run at once (a frozen-network test is one
// thread); files are read and written on this thread only (the HDF5 library is not thread-safe).
int run_replicates(const RunArgs& a) {
  constexpr std::uint64_t replicates = 3;
  std::vector<VirtualTestSpec> specs;
  for (std::uint64_t seed = 1; seed <= replicates; ++seed)
    specs.push_back(clay_spec(a, seed, fs::path(a.output) / fmt::format("replicate_{}", seed)));
  std::vector<std::optional<waves::VirtualTestResult>> results(specs.size());
  StageBars bars;
  for (std::size_t first = 0; first < specs.size(); first += 2) {
    std::future<waves::VirtualTestResult> second;
    if (first + 1 < specs.size())
      second = std::async(std::launch::async, [&, k = first + 1] { return waves::run_virtual_test(specs[k].plan, specs[k].options); });
    results[first] = waves::run_virtual_test(specs[first].plan, specs[first].options, [&](const std::string& stage, double f) {
      bars.update(fmt::format("{} (replicates {}{})", stage, first + 1, second.valid() ? fmt::format(" and {}", first + 2) : ""), f);
    });
    if (second.valid()) results[first + 1] = second.get();
  }
  bars.finish();
  nlohmann::ordered_json docs = nlohmann::ordered_json::array();
  std::vector<waves::Headline> headlines;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const fs::path dir = fs::path(a.output) / fmt::format("replicate_{}", k + 1);
    docs.push_back(report_virtual_test(specs[k], *results[k], {dir, false, true}));
    headlines.push_back(results[k]->headline);
  }
  const waves::Headline h = waves::replicate_headline(headlines);
  if (a.json) {
    nlohmann::ordered_json headline{{"vs_m_s", h.vs_m_s},
                                    {"vs_ci95_m_s", {h.vs_ci95_low_m_s, h.vs_ci95_high_m_s}},
                                    {"g0_pa", h.g0_pa},
                                    {"g0_ci95_pa", {h.g0_ci95_low_pa, h.g0_ci95_high_pa}},
                                    {"g0_saturated_pa", h.g0_saturated_pa},
                                    {"method", h.method},
                                    {"flags", h.flags}};
    std::cout << json_text(nlohmann::ordered_json{{"scene", specs.front().title}, {"headline", headline}, {"replicates", docs}})
              << "\n";
    return 0;
  }
  fmt::print("{}: the virtual bender test on {} replicates\n", specs.front().title, replicates);
  fmt::print("  Vs = {:.4g} m/s (95 % {:.4g}-{:.4g}), G0 = {:.4g} MPa (95 % {:.4g}-{:.4g}); {:.4g} MPa with the pore "
             "fluid's mass\n    from the {}\n    flags: {}\n",
             h.vs_m_s, h.vs_ci95_low_m_s, h.vs_ci95_high_m_s, h.g0_pa / 1e6, h.g0_ci95_low_pa / 1e6, h.g0_ci95_high_pa / 1e6,
             h.g0_saturated_pa / 1e6, h.method, h.flags.empty() ? std::string("none") : fmt::format("{}", fmt::join(h.flags, " ")));
  fmt::print("  {:<10} {:>14} {:>18} {:>10} {:>8} {:>22}\n", "replicate", "Vs0 (m/s)", "95 %", "sigma'z (kPa)", "e",
             "static sqrt(G/rho) (m/s)");
  for (std::size_t k = 0; k < docs.size(); ++k) {
    const auto& d = docs[k];
    const auto& hk = d.at("headline");
    fmt::print("  {:<10} {:>14.4g} {:>8.4g}-{:<9.4g} {:>10.3g} {:>8.4g} {:>22.4g}\n", k + 1, hk.at("vs_m_s").get<double>(),
               hk.at("vs_ci95_m_s")[0].get<double>(), hk.at("vs_ci95_m_s")[1].get<double>(),
               d.at("specimen").at("vertical_stress_pa").get<double>() / 1e3, d.at("specimen").at("void_ratio").get<double>(),
               d.at("static_probe").is_object() ? d.at("static_probe").at("vs_m_s").get<double>() : std::nan(""));
  }
  fmt::print("  each replicate's full report, plots and signals: {}/replicate_N/ (report.txt, shot.h5, ...)\n", a.output);
  return 0;
}

// An option the chosen scene would ignore is refused before any work.
void refuse_ignored_options(const RunArgs& a) {
  const bool clay = a.scene == "clay";
  for (const CLI::Option* o : clay ? a.lattice_only : a.clay_only)
    if (o->count() > 0)
      throw UsageError(fmt::format("run --scene {}: {} applies to the {} only", a.scene, o->get_name(),
                                   clay ? "lattice scenes" : "clay scene"));
}

int run(const RunArgs& a) {
  refuse_ignored_options(a);
  const std::map<std::string, waves::LatticeKind> lattices{{"square-lattice", waves::LatticeKind::square},
                                                          {"hexagonal-lattice", waves::LatticeKind::hexagonal}};
  if (a.scene != "clay") return run_virtual_test(lattice_spec(lattices.at(a.scene), a), {a.output, a.json});
  if (a.seed) return run_virtual_test(clay_spec(a, *a.seed, a.output), {a.output, a.json});
  return run_replicates(a);
}

} // namespace

Command run_command() {
  return {"run", "Run the default virtual bender-element test on a built-in scene (Vs, G0 by method, plots)",
          [](CLI::App& sub) -> Action {
            auto a = std::make_shared<RunArgs>();
            sub.add_option("--scene", a->scene, "Built-in scene")
                ->capture_default_str()
                ->check(CLI::IsMember({"clay", "square-lattice", "hexagonal-lattice"}));
            sub.add_option("--output", a->output, "Folder for shot.csv, shot.png, arrivals.png")->capture_default_str();
            sub.add_flag("--json", a->json, "Print one JSON object on stdout");
            a->lattice_only = {sub.add_option("--lattice-rows", a->lattice_rows, "Lattice scenes: rows (height)")
                                   ->capture_default_str()->check(CLI::Range(32, 1000000)),
                               sub.add_option("--lattice-columns", a->lattice_columns, "Lattice scenes: spheres per row")
                                   ->capture_default_str()->check(CLI::Range(3, 1000000))};
            sub.add_option("--threads", a->threads, "Threads: the pulse and quiet runs side by side, each on a share")
                ->capture_default_str()->check(CLI::Range(1, 256));
            a->clay_only.push_back(sub.add_option("--seed", a->seed,
                           "Clay: test this replicate alone (1-3 shipped; others prepared in memory, minutes); "
                           "without it, replicates 1-3 and their mean")
                ->check(CLI::PositiveNumber));
            a->clay_only.push_back(sub.add_flag("--linearity-check", a->linearity_check,
                                                "Clay: add the half-amplitude run that measures how linear the response is"));
            for (const CLI::Option* o : add_specimen_test_options(sub, a->settings)) a->clay_only.push_back(o);
            return [a] { return run(*a); };
          }};
}

} // namespace benderlab::cli
