#pragma once
// What the stages of a specimen (stages.cpp) and of a periodic cell (cell_stages.cpp) share: the
// checks of their settings, the progress meter and the relaxation loop.
#include "benderlab/dem/stages.hpp"

#include "number_text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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
  // relaxed or unloaded (StageStop), or the step cap came first (StageStop::step_cap)
  StageStop stop = StageStop::step_cap;
  std::uint64_t steps = 0;
  std::string state;     // the energies reached and the target
};

// The kinetic energy the relaxation criterion counts: all of it for rods (a rod's spheres spin
// with the rod), only the translation for lone spheres, where a rattler that touches nothing keeps
// its spin for ever (the drag acts on translation; measured: 2.19 J of spin left in a 400-sphere
// cell, with 1e-5 J of translation, docs/periodic-cell.md).
enum class RelaxedMotion { translation_and_spin, translation };

// Runs with the relaxation's drag until kinetic / stored energy falls below the target
// (StageStop::relaxed). A repulsive packing (settings.repulsive_packing) counts its Coulombian
// potential as stored energy (>= 0 there), and its stage also ends once it has let go of its load
// and is at rest (StageStop::unloaded): stored AND kinetic energy of the whole packing below the
// target times one pair's Coulombian energy at contact, kCoul delta*^2 / 2, a scale of the
// parameters, so that a resumed stage ends where the first would have. That is the ending of a
// face-to-face packing that the isotropic compression pressed together only while the walls moved:
// once they stop, the repulsion pushes its rods out to the edge of each other's range, where the
// ratio of the first ending stops falling (both energies fall together; measured, 60 all-negative
// rods of the Chapter 4 scene: kinetic / stored 1e-2 after 5e6 steps, 417 pairs within range by
// at most 3.5e-9 m of the 5e-7 m range, the stored energy falling 6 % per 20,000 steps) or becomes
// a ratio of round-off (40 rods: 6.8e-35 J of kinetic over 2.6e-37 J of wall springs, every rod
// beyond the others' range).
// Progress estimate: how far log(kinetic / stored) has come from its first value towards the target.
template <int D>
RelaxationOutcome run_relaxation(System<D>& system, const RelaxationSettings& settings, const StageProgress& progress,
                                 RelaxedMotion counted) {
  check_relaxation_settings(settings);
  if (settings.repulsive_packing && !is_repulsive_packing(system)) {
    throw std::invalid_argument("relaxation: repulsive_packing needs the Coulombian term on and charges of "
                                "one sign (all_negative), so that no pair attracts");
  }
  system.set_background_damping(settings.background_damping_kg_s);
  ProgressMeter meter(progress);
  const double tolerance = settings.kinetic_to_elastic;
  const CoulombParameters& coulomb = system.parameters().coulomb;
  const double at_rest_j = tolerance * 0.5 * coulomb.stiffness_n_m * coulomb.range_m * coulomb.range_m;
  const double goal = std::log(tolerance);
  double first = std::numeric_limits<double>::quiet_NaN();
  RelaxationOutcome outcome;
  while (outcome.steps < settings.max_steps) {
    const std::uint64_t chunk = std::min(settings.check_interval_steps, settings.max_steps - outcome.steps);
    system.run(chunk);
    outcome.steps += chunk;
    const Energies e = system.energies();
    const double kinetic = counted == RelaxedMotion::translation ? e.translational_kinetic_j : e.kinetic_j();
    const double stored = stored_spring_energy_j(e) + (settings.repulsive_packing ? e.coulomb_j : 0.0);
    std::ostringstream state;
    state << (counted == RelaxedMotion::translation ? "translational " : "") << "kinetic / "
          << (settings.repulsive_packing ? "(spring + Coulombian)" : "spring") << " energy " << kinetic / stored
          << ", target below " << tolerance;
    if (kinetic < tolerance * stored) {
      outcome.stop = StageStop::relaxed;
    } else if (settings.repulsive_packing && stored < at_rest_j && kinetic < at_rest_j) {
      state << "; unloaded: stored energy " << stored << " J and kinetic " << kinetic << " J, both below "
            << tolerance << " x kCoul delta*^2 / 2 = " << at_rest_j << " J";
      outcome.stop = StageStop::unloaded;
    }
    outcome.state = state.str();
    if (outcome.stop != StageStop::step_cap) return outcome;
    const double log_ratio = std::log(kinetic / stored);
    if (!std::isfinite(first)) first = log_ratio;
    if (std::isfinite(first) && first > goal) meter.report((first - log_ratio) / (first - goal));
  }
  return outcome;
}

} // namespace benderlab::dem
