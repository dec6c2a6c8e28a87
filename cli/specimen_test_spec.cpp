#include "specimen_test_spec.hpp"

#include "cli_checks.hpp"
#include "configuration_plot.hpp"
#include "progress_bar.hpp"

#include "benderlab/dem/measurements.hpp"
#include "benderlab/dem/specimen.hpp"
#include "benderlab/dem/stages.hpp"
#include "benderlab/models/effective_density.hpp"

#include <filesystem>
#include <map>

#include <fmt/core.h>

namespace benderlab::cli {

std::string relax_for_test(dem::System<2>& specimen, std::uint64_t max_steps) {
  for (std::size_t w = 0; w < specimen.walls().size(); ++w) specimen.wall(w).motion = {};
  dem::RelaxationSettings settings;
  settings.max_steps = max_steps;
  // A face-to-face (all-negative) specimen stores its energy in the repulsion, not in springs.
  settings.repulsive_packing = dem::is_repulsive_packing(specimen);
  StageBars bars;
  std::string what;
  try {
    const dem::StageReport r = dem::relax(specimen, settings, [&](double f) { bars.update("relaxation before the test", f); });
    what = fmt::format("{} before the test: {} steps, {}",
                       r.stop == dem::StageStop::unloaded ? "relaxed to an unloaded packing" : "relaxed", r.steps, r.why);
  } catch (const dem::StageError& e) {
    what = fmt::format("NOT relaxed before the test (tested as it is): {}", e.what());
  }
  bars.finish();
  fmt::print(stderr, "{}\n", what);
  return what;
}


VirtualTestSpec specimen_test_spec(const std::string& title, const dem::System<2>& specimen,
                                   const dem::SystemSettings& system, const waves::SpecimenBenderSettings& settings,
                                   double fluid_density_kg_m3, std::optional<double> permittivity, bool static_probe) {
  const waves::SpecimenBenderPlan plan = waves::plan_specimen_bender_test(specimen, settings);
  VirtualTestSpec spec;
  spec.title = title;
  spec.plan = waves::specimen_test_plan(specimen, system, settings, fluid_density_kg_m3, static_probe);
  spec.static_shear_modulus_pa = plan.mean_field.shear_modulus_pa;
  const double width = dem::box_width_m(specimen);
  const double t = plan.thickness_m;

  const dem::Coordination k = dem::coordination(specimen);
  const double top_pa = dem::wall_normal_stress(specimen, dem::index_of(dem::BoxWall::top), width, t);
  const double bottom_pa = dem::wall_normal_stress(specimen, dem::index_of(dem::BoxWall::bottom), width, t);
  const double loaded = static_cast<double>(k.force_carrying_rods) / static_cast<double>(k.rods);
  spec.specimen_measures = {{"vertical_stress_pa", 0.5 * (top_pa + bottom_pa)},
                            {"void_ratio", dem::specimen_void_ratio(specimen)},
                            {"rods", static_cast<double>(k.rods)},
                            {"force_carrying_rod_fraction", loaded},
                            {"mechanical_contacts", static_cast<double>(k.mechanical_contacts)},
                            {"long_range_interactions", static_cast<double>(k.long_range_interactions)},
                            {"edge_to_face_contacts", static_cast<double>(k.edge_to_face_contacts)},
                            {"mechanical_rod_pairs_per_rod", k.mechanical_per_rod},
                            {"long_range_rod_pairs_per_rod", k.long_range_per_rod}};
  // Equal rods: the mass fraction of force-carrying rods is their number fraction.
  spec.dem_effective_density_factor = loaded;
  if (permittivity)
    spec.thesis_effective_density_factor = models::effective_density_factor(0.5 * (top_pa + bottom_pa), *permittivity);
  spec.notes = {
      fmt::format("specimen {:.4g} x {:.4g} um, {} spheres, void ratio {:.4g}, sigma'z {:.4g} kPa (top) / {:.4g} kPa "
                  "(bottom)",
                  1e6 * width, 1e6 * dem::box_height_m(specimen), specimen.particles().size(),
                  dem::specimen_void_ratio(specimen),
                  dem::wall_normal_stress(specimen, dem::index_of(dem::BoxWall::top), width, t) / 1e3,
                  dem::wall_normal_stress(specimen, dem::index_of(dem::BoxWall::bottom), width, t) / 1e3),
      fmt::format("pseudo-2-D volume: box area x slab thickness 2R = {:.3g} um (stresses, density and G0 per the "
                  "same slab; docs/virtual-bender-test.md, Density)",
                  1e6 * t),
      fmt::format("transmitter: the {} spheres of the rods within {:.3g} um of the bottom wall, moved along {} ({} wave); "
                  "receivers: {} slabs {:.3g} um thick up to the top wall ('output' next to it)",
                  plan.test.transmitter.size(), 1e6 * settings.transmitter_gap_m,
                  settings.axis == waves::DriveAxis::x ? "x" : "z",
                  settings.axis == waves::DriveAxis::x ? "a shear" : "a compression", plan.test.receivers.size(),
                  1e6 * plan.slab_spacing_m),
      fmt::format("mean-field (Voigt) Vs estimate {:.4g} m/s ({} mechanical contacts, {} long-range springs), "
                  "an upper bound: it sets the probe run's pulse (at most 0.1 of the cut-off) when there is one",
                  plan.vs_estimate_m_s, plan.mean_field.mechanical_contacts, plan.mean_field.long_range_springs),
      settings.dynamics == waves::Dynamics::dem
          ? "receiver signals: the DEM run with the pulse minus the same run without it (removes the specimen's creep)"
          : "receiver signals: the frozen contact network's response (the DEM's springs and dashpots about this state, "
            "nothing sliding or opening; --dynamics dem for the DEM itself)"};
  if (fluid_density_kg_m3 == 0.0)
    spec.notes.push_back("no pore fluid density given (--fluid-density): the saturated G0 is the dry one");
  if (dem::has_side_walls(specimen)) {
    spec.notes.push_back("no static shear probe: between fixed side walls a simple shear pushes the rods into the walls: "
                         "test a laterally periodic specimen for it (benderlab bender SNAPSHOT --laterally-periodic)");
  } else if (!static_probe) {
    spec.notes.push_back("no static shear probe: left out (--no-static-probe)");
  } else {
    spec.notes.push_back(fmt::format("static shear probe of the frozen network: held at the driven rods and at the rods "
                                     "within {:.3g} um of the top wall, {}",
                                     1e6 * settings.transmitter_gap_m,
                                     spec.plan.static_probe->solved ? "solved" : spec.plan.static_probe->note));
  }
  return spec;
}

std::vector<std::filesystem::path> write_tested_configuration(const dem::System<2>& specimen, const std::string& title,
                                                              const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path configuration = std::filesystem::path(dir) / "configuration.png";
  const std::filesystem::path chains = std::filesystem::path(dir) / "force_chains.png";
  write_configuration_plot(specimen, title + ": as tested", configuration);
  write_force_chain_plot(specimen, title + ": force chains", chains);
  return {configuration, chains};
}

std::vector<CLI::Option*> add_specimen_test_options(CLI::App& sub, waves::SpecimenBenderSettings& s) {
  return {
      sub.add_option("--l-over-lambda", s.l_over_lambda, "Target L/lambda at the top receiver")
          ->capture_default_str()->check(plausible({0.1, 100.0, "", "", ""})),
      sub.add_option("--transmitter-gap", s.transmitter_gap_m,
                     "Rods whose surface is this close to the bottom wall (m) are driven")
          ->capture_default_str()->check(plausible({0.0, 1e-4, "m", "", "a gap in um? give it in m"})),
      sub.add_option("--strain", s.shear_strain, "Target shear strain amplitude")
          ->capture_default_str()->check(plausible({1e-12, 1e-3, "", "", "a strain in percent? give the ratio"})),
      sub.add_option("--layers", s.receiver_layers, "Receiver layers between transmitter and top wall")
          ->capture_default_str()->check(CLI::Range(1, 10000)),
      sub.add_option("--slab-thickness", s.slab_thickness_m, "Receiver slabs about this thick (m), instead of --layers")
          ->capture_default_str()->check(plausible({0.0, 1e-3, "m", "", "a thickness in um? give it in m"})),
      sub.add_option("--dynamics", s.dynamics,
                     "What moves: the DEM (pulse minus a quiet run) or its frozen contact network (linear, no creep)")
          ->transform(CLI::CheckedTransformer(std::map<std::string, waves::Dynamics>{
              {"dem", waves::Dynamics::dem}, {"frozen-network", waves::Dynamics::frozen_network}}))
          ->capture_default_str(),
      sub.add_option("--wave", s.axis, "The source's motion: along x (a shear wave) or z (a compression wave)")
          ->transform(CLI::CheckedTransformer(std::map<std::string, waves::DriveAxis>{
              {"shear", waves::DriveAxis::x}, {"compression", waves::DriveAxis::z}}))
          ->capture_default_str(),
      sub.add_option("--cycles", s.cycles, "Sine cycles in the pulse")->capture_default_str()->check(CLI::Range(1, 100)),
      sub.add_option("--travel-times", s.travel_times, "Run length after the pulse, in L / Vs_estimate")
          ->capture_default_str()->check(plausible({0.5, 1000.0, "", "", ""})),
      sub.add_option("--record-scale", s.record_scale,
                     "Times the planned record after the pulse (the record-length check)")
          ->capture_default_str()->check(plausible({0.1, 100.0, "", "", ""})),
      sub.add_option("--samples-per-period", s.samples_per_period, "Samples per pulse period (>= 20)")
          ->capture_default_str()->check(CLI::Range(20, 100000)),
  };
}

} // namespace benderlab::cli
