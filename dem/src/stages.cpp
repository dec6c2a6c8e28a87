#include "benderlab/dem/stages.hpp"

#include "benderlab/dem/measurements.hpp"
#include "benderlab/dem/specimen.hpp"

#include "number_text.hpp"
#include "stage_helpers.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace benderlab::dem {
namespace {

// Out-of-plane thickness of the pseudo-2-D slab: one sphere diameter.
double slab_thickness_m(const System<2>& system) {
  const auto& radius = system.particles().radius;
  if (radius.empty()) throw std::invalid_argument("stage: the specimen has no spheres");
  return 2.0 * *std::max_element(radius.begin(), radius.end());
}

// The 1-D loop reads these at every step: it passes the thickness it found once (a search over
// all radii, which cost 6 % of a 300-rod Simulation's time when done twice per step).
double vertical_stress_pa(const System<2>& system, double thickness_m) {
  return wall_normal_stress(system, index_of(BoxWall::top), box_width_m(system), thickness_m);
}
double vertical_stress_pa(const System<2>& system) { return vertical_stress_pa(system, slab_thickness_m(system)); }

double bottom_stress_pa(const System<2>& system, double thickness_m) {
  return wall_normal_stress(system, index_of(BoxWall::bottom), box_width_m(system), thickness_m);
}
double bottom_stress_pa(const System<2>& system) { return bottom_stress_pa(system, slab_thickness_m(system)); }

double horizontal_stress_pa(const System<2>& system) {
  return specimen_horizontal_stress_pa(system, slab_thickness_m(system));
}

StageReport report_of(const System<2>& system, std::uint64_t steps, StageStop stop, std::string why) {
  StageReport r;
  r.steps = steps;
  r.vertical_stress_pa = vertical_stress_pa(system);
  r.bottom_stress_pa = bottom_stress_pa(system);
  r.horizontal_stress_pa = horizontal_stress_pa(system);
  r.void_ratio = specimen_void_ratio(system);
  r.stop = stop;
  r.why = std::move(why);
  return r;
}

// Every wall still, moving along no table: stages own the wall motion. A laterally periodic
// specimen has no right wall: only the isotropic compression moves one, and it needs side walls.
void set_wall_speeds(System<2>& system, double top_m_s, double right_m_s) {
  for (std::size_t w = 0; w < system.walls().size(); ++w) system.wall(w).motion = WallMotion{};
  system.wall(index_of(BoxWall::top)).motion.velocity_m_s = top_m_s;
  if (has_side_walls(system)) system.wall(index_of(BoxWall::right)).motion.velocity_m_s = right_m_s;
}

[[noreturn]] void throw_at_cap(const System<2>& system, const char* stage, std::uint64_t steps,
                               const std::string& state) {
  std::ostringstream msg;
  msg << stage << ": stopped at the cap of " << steps << " steps before its criterion (" << state
      << "); raise max_steps or check the settings";
  throw StageError(msg.str(), report_of(system, steps, StageStop::step_cap, "step cap: " + state));
}

// The affine velocity of a homogeneous compression at the walls' current speeds, for every rod
// as a rigid body (taken at its centre of mass); `sign` +1 adds it, -1 takes it away.
void add_affine_velocity(System<2>& system, double sign) {
  const double width = box_width_m(system);
  const double height = box_height_m(system);
  const double x_left = has_side_walls(system) ? system.walls()[index_of(BoxWall::left)].offset_m : 0.0;
  const double z_bottom = system.walls()[index_of(BoxWall::bottom)].offset_m;
  // Without side walls the box deformation carries the rods along x (run_with_periodic_width).
  const double u_right = has_side_walls(system) ? system.walls()[index_of(BoxWall::right)].motion.velocity_m_s : 0.0;
  const double u_top = system.walls()[index_of(BoxWall::top)].motion.velocity_m_s;
  Particles<2>& p = system.mutable_particles();

  struct Body {
    double mass = 0.0;
    Vec<2> moment = Vec<2>::Zero(); // sum of m x
  };
  std::map<std::int32_t, Body> rods;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.rod[i] == no_rod) continue;
    Body& body = rods[p.rod[i]];
    body.mass += p.mass[i];
    body.moment += p.mass[i] * p.position[i];
  }
  const auto affine = [&](const Vec<2>& x) {
    return Vec<2>(-u_right * (x.x() - x_left) / width, -u_top * (x.y() - z_bottom) / height);
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<2> at = p.rod[i] == no_rod ? p.position[i] : Vec<2>(rods[p.rod[i]].moment / rods[p.rod[i]].mass);
    p.velocity[i] += sign * affine(at);
  }
}

// A laterally periodic specimen: `steps` steps in which the periodic width shrinks with the height
// (the top wall moving in at `top_speed_m_s`), so that the box keeps its shape as the walled one
// does with its right wall.
void run_with_periodic_width(System<2>& system, std::uint64_t steps, double top_speed_m_s) {
  for (std::uint64_t s = 0; s < steps; ++s) {
    const double strain = -top_speed_m_s * system.time_step_s() / box_height_m(system);
    system.deform_periodic_box(Vec<2>(strain, 0.0));
    system.step();
  }
}

} // namespace

StageReport compress_isotropically(System<2>& system, const IsotropicCompressionSettings& settings,
                                   const StageProgress& progress) {
  const char* stage = "isotropic compression";
  const bool side_walls = has_side_walls(system);
  require_finite(settings.wall_speed_m_s, stage, "wall speed", "m/s", true);
  require_finite(settings.interactions_per_rod, stage, "interactions per rod", "", true);
  require_finite(settings.height_to_width, stage, "height to width ratio", "", true);
  require_positive_count(settings.check_interval_steps, stage, "check interval");
  require_positive_count(settings.max_steps, stage, "max steps");
  system.set_background_damping(settings.background_damping_kg_s);
  set_wall_speeds(system, settings.wall_speed_m_s, settings.wall_speed_m_s / settings.height_to_width);
  if (!settings.affine_velocity_given) add_affine_velocity(system, 1.0);
  const auto stop_moving = [&] {
    add_affine_velocity(system, -1.0); // at the walls' speeds, so before they stop
    set_wall_speeds(system, 0.0, 0.0);
  };

  ProgressMeter meter(progress);
  std::ostringstream state;
  const double solid_area = solid_area_m2(system.particles());
  for (std::uint64_t steps = 0; steps < settings.max_steps;) {
    const std::uint64_t chunk = std::min(settings.check_interval_steps, settings.max_steps - steps);
    if (side_walls) {
      system.run(chunk);
    } else {
      run_with_periodic_width(system, chunk, settings.wall_speed_m_s);
    }
    steps += chunk;
    if (box_area_m2(system) <= solid_area) {
      // The walls have crushed the rods: no void is left to measure, and nothing to report.
      stop_moving();
      std::ostringstream msg;
      msg << stage << ": after " << steps << " steps the box (" << box_width_m(system) << " x "
          << box_height_m(system) << " m) is smaller than the rods' area " << solid_area
          << " m^2 and the transition was not reached (" << state.str()
          << "); a box too narrow for the rods to reach the criterion, or walls too fast";
      throw std::runtime_error(msg.str());
    }
    const double top = vertical_stress_pa(system);
    const double right = horizontal_stress_pa(system);
    const Coordination c = coordination(system);
    const double per_rod = c.mechanical_per_rod + c.long_range_per_rod;
    state.str("");
    state << "top wall " << top << " Pa, " << (side_walls ? "right wall " : "sigma_xx ") << right << " Pa, " << per_rod
          << " interactions per rod (" << c.mechanical_per_rod << " mechanical), transition at "
          << settings.interactions_per_rod;
    if (top > 0.0 && right > 0.0 && per_rod >= settings.interactions_per_rod) {
      stop_moving();
      return report_of(system, steps, StageStop::fluid_solid_transition, state.str());
    }
    meter.report(per_rod / settings.interactions_per_rod);
  }
  stop_moving();
  throw_at_cap(system, stage, settings.max_steps, state.str());
}

template <int D> bool is_repulsive_packing(const System<D>& system) {
  const std::vector<std::int8_t>& charge = system.particles().charge;
  if (!system.sphere_features().charges || charge.empty()) return false;
  const auto [lowest, highest] = std::minmax_element(charge.begin(), charge.end());
  return *lowest * *highest >= 0; // int8 products promote to int
}

template bool is_repulsive_packing(const System<2>&);
template bool is_repulsive_packing(const System<3>&);

StageReport relax(System<2>& system, const RelaxationSettings& settings, const StageProgress& progress) {
  const char* stage = "relaxation";
  require_specimen_box(system);
  check_relaxation_settings(settings);
  set_wall_speeds(system, 0.0, 0.0);
  const RelaxationOutcome outcome = run_relaxation(system, settings, progress, RelaxedMotion::translation_and_spin);
  if (outcome.stop != StageStop::step_cap) return report_of(system, outcome.steps, outcome.stop, outcome.state);
  throw_at_cap(system, stage, settings.max_steps, outcome.state);
}

namespace {

// The far-Coulomb interval of a stage, and the one before it back when the stage ends.
class FarCoulombIntervalForStage {
public:
  FarCoulombIntervalForStage(System<2>& system, std::uint32_t steps)
      : system_(system), before_(system.far_coulomb_interval()) {
    system.set_far_coulomb_interval(steps);
  }
  ~FarCoulombIntervalForStage() { system_.set_far_coulomb_interval(before_); }
  FarCoulombIntervalForStage(const FarCoulombIntervalForStage&) = delete;
  FarCoulombIntervalForStage& operator=(const FarCoulombIntervalForStage&) = delete;

private:
  System<2>& system_;
  std::uint32_t before_;
};

// Shared by loading (direction +1, the top wall moves down) and unloading (-1).
StageReport move_top_wall_to_stress(System<2>& system, const OneDimensionalSettings& settings,
                                    const StageProgress& progress, double direction) {
  const bool loading = direction > 0.0;
  const char* stage = loading ? "1-D loading" : "1-D unloading";
  require_specimen_box(system);
  require_finite(settings.wall_step_m, stage, "wall step", "m per time step", true);
  require_finite(settings.target_stress_pa, stage, "target stress", "Pa", false);
  require_positive_count(settings.max_steps, stage, "max steps");
  require_positive_count(settings.progress_interval_steps, stage, "progress interval");
  require_positive_count(settings.free_wall_steps, stage, "free wall steps");
  const double thickness = slab_thickness_m(system);
  const auto controlled = [&] {
    return controlled_stress_pa(vertical_stress_pa(system, thickness), bottom_stress_pa(system, thickness), loading);
  };
  const char* which = loading ? "the lower" : "the higher";
  const double start = controlled();
  const double target = settings.target_stress_pa;
  if (loading ? !(target > start) : !(target < start)) {
    // start + 0.0: a wall that nothing touches reads -0, which would print as "-0 Pa".
    throw std::invalid_argument(std::string(stage) + ": target vertical stress " + number_text(target) +
                                " Pa must be " + (loading ? "above" : "below") + " the current " +
                                number_text(start + 0.0) + " Pa (" + which + " of the top and bottom walls)");
  }
  system.set_background_damping(settings.background_damping_kg_s);
  const FarCoulombIntervalForStage far_coulomb(system, settings.far_coulomb_every_steps);
  set_wall_speeds(system, direction * settings.wall_step_m / system.time_step_s(), 0.0);

  ProgressMeter meter(progress);
  std::uint64_t free_steps = 0; // top wall touching nothing, in a row
  for (std::uint64_t steps = 1; steps <= settings.max_steps; ++steps) {
    system.step();
    const double stress = controlled();
    if (loading ? stress >= target : stress <= target) {
      set_wall_speeds(system, 0.0, 0.0);
      return report_of(system, steps, StageStop::target_stress_reached,
                       std::string(which) + " of the top and bottom wall stresses, " + number_text(stress) +
                           " Pa, reached the target " + number_text(target) + " Pa");
    }
    free_steps = system.walls()[index_of(BoxWall::top)].force_n.isZero(0.0) ? free_steps + 1 : 0;
    if (!loading && free_steps >= settings.free_wall_steps) {
      set_wall_speeds(system, 0.0, 0.0);
      return report_of(system, steps, StageStop::top_wall_free,
                       "the top wall has touched nothing for " + std::to_string(free_steps) +
                           " steps; the bottom wall still carries " + number_text(bottom_stress_pa(system)) +
                           " Pa, above the target " + number_text(target) +
                           (has_side_walls(system) ? " Pa (the specimen is held by the side walls)"
                                                           : " Pa (the specimen has come apart from the top wall)"));
    }
    if (steps % settings.progress_interval_steps == 0) meter.report((stress - start) / (target - start));
  }
  set_wall_speeds(system, 0.0, 0.0);
  throw_at_cap(system, stage, settings.max_steps,
               std::string(which) + " of the top and bottom wall stresses " + number_text(controlled()) +
                   " Pa, target " + number_text(target) + " Pa");
}

} // namespace

StageReport load_to_stress(System<2>& system, const OneDimensionalSettings& settings, const StageProgress& progress) {
  return move_top_wall_to_stress(system, settings, progress, 1.0);
}

StageReport unload_to_stress(System<2>& system, const OneDimensionalSettings& settings,
                             const StageProgress& progress) {
  return move_top_wall_to_stress(system, settings, progress, -1.0);
}

} // namespace benderlab::dem
