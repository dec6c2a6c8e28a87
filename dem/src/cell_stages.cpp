// The stages of the periodic cell (periodic_cell.hpp, thesis Appendix B 8.2): the box deforms at
// a constant true strain rate, exp(-rate dt) per step, so equal times give equal strains.
#include "benderlab/dem/periodic_cell.hpp"

#include "stage_helpers.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace benderlab::dem {
namespace {

CellReport report_of(const System<3>& system, std::uint64_t steps, StageStop stop, std::string why) {
  return {steps, measure_cell(system), stop, std::move(why)};
}

double solid_fraction(const System<3>& system) { return 1.0 / (1.0 + cell_void_ratio(system)); }

} // namespace

CellReport compress_cell_isotropically(System<3>& system, const CellIsotropicSettings& settings,
                                       const StageProgress& progress, const CellSampler& sample) {
  const char* stage = "isotropic compression";
  require_finite(settings.strain_rate_1_s, stage, "strain rate", "1/s", true);
  require_finite(settings.spring_energy_target_j, stage, "spring energy target", "J", true);
  require_positive_count(settings.check_interval_steps, stage, "check interval");
  require_positive_count(settings.max_steps, stage, "max steps");
  system.set_background_damping(settings.background_damping_kg_s);
  const double strain = std::expm1(-settings.strain_rate_1_s * system.time_step_s());
  const Vec<3> increment = Vec<3>::Constant(strain);

  ProgressMeter meter(progress);
  std::ostringstream state;
  for (std::uint64_t steps = 0; steps < settings.max_steps;) {
    const std::uint64_t chunk = std::min(settings.check_interval_steps, settings.max_steps - steps);
    for (std::uint64_t s = 0; s < chunk; ++s) {
      system.deform_periodic_box(increment);
      system.step();
    }
    steps += chunk;
    if (sample) sample(system);
    const double spring = stored_spring_energy_j(system.energies());
    const double fraction = solid_fraction(system);
    state.str("");
    state << "spring energy " << spring << " J, target " << settings.spring_energy_target_j << " J, solid fraction "
          << fraction;
    if (spring >= settings.spring_energy_target_j) {
      return report_of(system, steps, StageStop::fluid_solid_transition, state.str());
    }
    if (fraction >= 1.0) {
      throw std::runtime_error(std::string(stage) + ": the cell is smaller than its spheres' volume after " +
                               std::to_string(steps) + " steps (" + state.str() +
                               "): a target too high for this stiffness, or a strain rate too fast");
    }
    meter.report(fraction / 0.64);
  }
  throw std::runtime_error(std::string(stage) + ": stopped at the cap of " + std::to_string(settings.max_steps) +
                           " steps before its criterion (" + state.str() + "); raise max_steps or check the settings");
}

CellReport relax_cell(System<3>& system, const RelaxationSettings& settings, const StageProgress& progress,
                      const CellSampler& sample) {
  const StageProgress each_check = [&](double fraction) {
    if (sample) sample(system);
    if (progress) progress(fraction);
  };
  const RelaxationOutcome outcome = run_relaxation(system, settings, each_check, RelaxedMotion::translation);
  if (outcome.stop == StageStop::step_cap) {
    throw std::runtime_error("relaxation: stopped at the cap of " + std::to_string(settings.max_steps) +
                             " steps before its criterion (" + outcome.state + "); raise max_steps or check the settings");
  }
  return report_of(system, outcome.steps, outcome.stop, outcome.state);
}

CellReport compress_cell_vertically(System<3>& system, const CellOedometerSettings& settings,
                                    const StageProgress& progress, const CellSampler& sample) {
  const char* stage = "1-D compression";
  require_finite(settings.strain_rate_1_s, stage, "strain rate", "1/s", true);
  require_finite(settings.vertical_strain, stage, "vertical strain", "", true);
  if (!(settings.vertical_strain < 1.0)) {
    throw std::invalid_argument(std::string(stage) + ": vertical strain " + std::to_string(settings.vertical_strain) +
                                " must be below 1");
  }
  require_positive_count(settings.sample_interval_steps, stage, "sample interval");
  system.set_background_damping(settings.background_damping_kg_s);
  const double rate_dt = settings.strain_rate_1_s * system.time_step_s();
  const double needed = std::ceil(-std::log1p(-settings.vertical_strain) / rate_dt);
  if (!(needed <= static_cast<double>(settings.max_steps))) {
    throw std::invalid_argument(std::string(stage) + ": a vertical strain of " + number_text(settings.vertical_strain) +
                                " at " + number_text(settings.strain_rate_1_s) + " / s takes " + number_text(needed) +
                                " steps, more than max_steps = " + std::to_string(settings.max_steps));
  }
  const auto steps = static_cast<std::uint64_t>(needed);
  const Vec<3> increment(0.0, 0.0, std::expm1(-rate_dt));
  ProgressMeter meter(progress);
  for (std::uint64_t s = 1; s <= steps; ++s) {
    system.deform_periodic_box(increment);
    system.step();
    if (s % settings.sample_interval_steps == 0 || s == steps) {
      if (sample) sample(system);
      meter.report(static_cast<double>(s) / static_cast<double>(steps));
    }
  }
  std::ostringstream why;
  why << "vertical strain " << -std::expm1(-rate_dt * static_cast<double>(steps)) << " reached in " << steps
      << " steps";
  return report_of(system, steps, StageStop::strain_reached, why.str());
}

} // namespace benderlab::dem
