#pragma once
// What the stages of a specimen (stages.cpp) and of a periodic cell (cell_stages.cpp) share: the
// checks of their settings, the progress meter and the relaxation loop.
#include "benderlab/dem/stages.hpp"

#include "number_text.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace benderlab::dem {

inline void require_positive_count(std::uint64_t value, const char* stage, const char* name) {
  if (value == 0) throw std::invalid_argument(std::string(stage) + ": " + name + " must be at least 1");
}

inline void require_finite(double value, const char* stage, const char* name, const char* unit, bool positive) {
  const bool ok = std::isfinite(value) && (positive ? value > 0.0 : value >= 0.0);
  if (!ok) {
    throw std::invalid_argument(std::string(stage) + ": " + name + " = " + number_text(value) + " " + unit +
                                (positive ? " must be finite and > 0" : " must be finite and >= 0"));
  }
}

// Passes a never-decreasing fraction in [0, 1] to the callback, when there is one.
class ProgressMeter {
public:
  explicit ProgressMeter(const StageProgress& callback) : callback_(callback) {}
  void report(double fraction) {
    if (!callback_) return;
    if (std::isfinite(fraction)) best_ = std::max(best_, std::clamp(fraction, 0.0, 1.0));
    callback_(best_);
  }

private:
  const StageProgress& callback_;
  double best_ = 0.0;
};

// Springs only: the Coulombian potential is negative under attraction (see stages.hpp).
inline double stored_spring_energy_j(const Energies& e) {
  return e.normal_elastic_j + e.tangential_elastic_j + e.rolling_elastic_j + e.bond_j;
}

inline void check_relaxation_settings(const RelaxationSettings& settings) {
  const char* stage = "relaxation";
  require_finite(settings.kinetic_to_elastic, stage, "kinetic to elastic energy ratio", "", true);
  require_finite(settings.background_damping_kg_s, stage, "background damping", "kg/s", false);
  require_positive_count(settings.check_interval_steps, stage, "check interval");
  require_positive_count(settings.max_steps, stage, "max steps");
}

struct RelaxationOutcome {
  bool relaxed = false;  // false: the step cap came first
  std::uint64_t steps = 0;
  std::string state;     // the ratio reached and the target
};

// The kinetic energy the relaxation criterion counts: all of it for rods (a rod's spheres spin
// with the rod), only the translation for lone spheres, where a rattler that touches nothing keeps
// its spin for ever (the drag acts on translation; measured: 2.19 J of spin left in a 400-sphere
// cell, with 1e-5 J of translation, docs/periodic-cell.md).
enum class RelaxedMotion { translation_and_spin, translation };

// Runs with the relaxation's drag until kinetic / spring energy falls below the target.
// Progress estimate: how far log(kinetic / spring) has come from its start towards the target.
template <int D>
RelaxationOutcome run_relaxation(System<D>& system, const RelaxationSettings& settings, const StageProgress& progress,
                                 RelaxedMotion counted) {
  check_relaxation_settings(settings);
  system.set_background_damping(settings.background_damping_kg_s);
  ProgressMeter meter(progress);
  const auto ratio_now = [&] {
    const Energies e = system.energies();
    const double kinetic = counted == RelaxedMotion::translation ? e.translational_kinetic_j : e.kinetic_j();
    return kinetic / stored_spring_energy_j(e);
  };
  const double start = std::log(ratio_now());
  const double goal = std::log(settings.kinetic_to_elastic);
  RelaxationOutcome outcome;
  while (outcome.steps < settings.max_steps) {
    const std::uint64_t chunk = std::min(settings.check_interval_steps, settings.max_steps - outcome.steps);
    system.run(chunk);
    outcome.steps += chunk;
    const double ratio = ratio_now();
    std::ostringstream state;
    state << (counted == RelaxedMotion::translation ? "translational " : "") << "kinetic / spring energy " << ratio << ", target below " << settings.kinetic_to_elastic;
    outcome.state = state.str();
    if (ratio < settings.kinetic_to_elastic) {
      outcome.relaxed = true;
      return outcome;
    }
    meter.report((start - std::log(ratio)) / (start - goal));
  }
  return outcome;
}

} // namespace benderlab::dem
