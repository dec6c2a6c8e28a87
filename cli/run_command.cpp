// benderlab run: the main job, a virtual bender-element test on a built-in scene (issue #6).
//   --scene clay (default): a small clay specimen (built_in_clay_scene.cpp) is prepared and loaded
//     to 20 kPa in memory, relaxed, and tested (a probe run, then the reported one);
//   --scene square-lattice | hexagonal-lattice: the regular lattices whose Vs is known
//     analytically (docs/lattice-waves.md), in about a second.
#include "built_in_clay_scene.hpp"
#include "command.hpp"
#include "progress_bar.hpp"
#include "specimen_test_spec.hpp"

#include "benderlab/experiments/compression_run.hpp"
#include "benderlab/experiments/compression_scene.hpp"
#include "benderlab/waves/lattice_bender_test.hpp"
#include "benderlab/waves/mean_field_stiffness.hpp"
#include "benderlab/waves/static_shear_probe.hpp"

#include <fmt/core.h>

#include <cmath>
#include <map>
#include <memory>
#include <optional>

namespace benderlab::cli {
namespace {

struct RunArgs {
  std::string scene = "clay";
  std::string output = "benderlab-run";
  bool json = false;
  int lattice_rows = 160;
  int lattice_columns = 4;
  int threads = 1;
  waves::SpecimenBenderSettings settings;
};

VirtualTestSpec clay_spec(const RunArgs& a) {
  const experiments::CompressionScene scene =
      experiments::parse_compression_scene(built_in_clay_scene_toml(), "built-in clay scene");
  std::optional<dem::SceneState<2>> loaded;
  StageBars bars;
  experiments::run_compression(
      scene, [&](const std::string& stage, double f) { bars.update(stage, f); },
      [&](const experiments::Milestone& m, const dem::System<2>& system) {
        if (m.kind == experiments::MilestoneKind::load_end) loaded = system.state();
      });
  bars.finish();
  dem::System<2> specimen(*loaded, scene.system);
  const std::string relaxation = relax_for_test(specimen);
  constexpr double water_permittivity = 80.0; // the built-in fluid (physics.md, Table 3.2)
  VirtualTestSpec spec = specimen_test_spec(scene.title, specimen, scene.system, a.settings, water_permittivity);
  spec.notes.push_back(relaxation);
  spec.pictures = write_tested_configuration(specimen, scene.title, a.output);
  return spec;
}

VirtualTestSpec lattice_spec(waves::LatticeKind kind, const RunArgs& a) {
  waves::LatticeSettings settings = waves::clay_sphere_lattice(kind, a.lattice_rows);
  settings.columns = a.lattice_columns;
  const waves::LatticeBenderPlan plan = waves::plan_lattice_bender_test(settings, 4.0, a.lattice_rows);
  VirtualTestSpec spec;
  spec.title = a.scene;
  spec.system.threads = a.threads;
  spec.state = plan.lattice.state;
  spec.test = plan.test;
  spec.travel_length_m = plan.travel_length_m;
  spec.bulk_density_kg_m3 = plan.density_kg_m3;
  spec.cutoff_frequency_hz = plan.cutoff_frequency_hz;
  spec.theory_vs_m_s = plan.theory_vs_m_s;
  const dem::System<2> system(plan.lattice.state, {});
  const double area = system.box().length_m().prod();
  spec.static_shear_modulus_pa = waves::mean_field_shear_stiffness(system, area, 2.0 * settings.radius_m).shear_modulus_pa;
  spec.static_probe = waves::static_shear_probe(plan.lattice.state, spec.system, plan.lattice.rows.front(),
                                                plan.lattice.rows.back(), system.box().length_m().x(),
                                                2.0 * settings.radius_m);
  spec.notes = {fmt::format("{} x {} spheres (R = 0.5 um, 2605 kg/m3, kn = 1e3 N/m, kt = 2/7 kn), periodic along x, "
                            "contacts preloaded by 1e-3 R; row 0 driven, receivers at 3/16 .. 12/16 of the height "
                            "('output' the last)",
                            settings.columns, a.lattice_rows),
                "pulse: one sine cycle for L/lambda = 4 at the analytic long-wave speed, strain 1e-6; the run ends before "
                "the echo from the top wall returns"};
  return spec;
}

int run(const RunArgs& a) {
  const std::map<std::string, waves::LatticeKind> lattices{{"square-lattice", waves::LatticeKind::square},
                                                          {"hexagonal-lattice", waves::LatticeKind::hexagonal}};
  if (a.scene == "clay") return run_virtual_test(clay_spec(a), {a.output, a.json});
  return run_virtual_test(lattice_spec(lattices.at(a.scene), a), {a.output, a.json});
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
            sub.add_option("--lattice-rows", a->lattice_rows, "Lattice scenes: rows (height)")
                ->capture_default_str()->check(CLI::Range(32, 1000000));
            sub.add_option("--lattice-columns", a->lattice_columns, "Lattice scenes: spheres per row")
                ->capture_default_str()->check(CLI::Range(3, 1000000));
            sub.add_option("--threads", a->threads, "Lattice scenes: OpenMP threads")->capture_default_str()->check(CLI::Range(1, 256));
            add_specimen_test_options(sub, a->settings);
            return [a] { return run(*a); };
          }};
}

} // namespace benderlab::cli
