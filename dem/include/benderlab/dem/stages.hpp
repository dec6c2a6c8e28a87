#pragma once
// The stages of the thesis' specimen preparation and oedometer test (3.4.1-3.4.2), run on a
// specimen of generate_gas (four walls bottom, top, left, right; see specimen.hpp):
//   1. isotropic compression: top and right walls move in at a constant speed, and the rods get
//      the matching affine velocity once, at the start; it stops at the fluid-solid transition;
//   2. relaxation: walls fixed, background dissipation, until kinetic < 1e-5 x elastic energy
//      (or, for a repulsive packing, until it has let go of its load and is at rest);
//   3. 1-D loading / unloading: the top wall moves a fixed distance per time step until the
//      vertical stress reaches a target.
// Stresses are wall forces per unit area of a slab one sphere diameter (2R, largest sphere) thick;
// the vertical stress is the top wall's (the bottom wall's is reported too), the horizontal one the
// right wall's.
//
// Choices (docs/specimen-preparation.md):
// - Affine velocity: v += -u_right (x - x_left) / W e_x - u_top (z - z_bottom) / H e_z, given once
//   at the start to every rod as a rigid body (the value at its centre of mass, so bonds are not
//   stretched). A free rod then keeps x / W constant exactly, so the gas is compressed
//   homogeneously instead of piling up at the moving walls. At the transition the walls stop and
//   the affine field at the current positions is taken away again, so nothing keeps streaming
//   into the stopped walls.
// - Fluid-solid transition: both moving walls carry a stress > 0 AND the mean number of other rods
//   a rod interacts with (mechanical contacts plus long-range-only interactions, measurements.hpp
//   coordination) is >= 3: a rigid rod in the plane has 3 degrees of freedom, and a frictional
//   contact fixes 2, so 3 interactions per rod is the isostatic (just rigid) count. Checked every
//   `check_interval_steps`.
// - Relaxation compares the kinetic energy with the energy stored in the springs (normal,
//   tangential, rolling, bonds); the Coulombian ramp potential is left out because attraction
//   makes it negative, which would make the ratio meaningless. A face-to-face (all-repulsive)
//   packing stores its energy in the repulsion alone (the rods touch only the walls), so its
//   scenes count the Coulombian potential too (RelaxationSettings::repulsive_packing).
// - Every stage has a step cap; reaching it throws StageError (with the report so far).
#include "benderlab/dem/system.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

namespace benderlab::dem {

// Called now and then with the part of the stage done, in [0, 1], never decreasing. The stop
// criteria are not linear in time, so it is an estimate (see each stage). It is called between
// two time steps after the stop criterion was found unmet, so a callback may throw to abandon the
// stage (Ctrl-C): the system is then left as it was, walls still moving, and calling the same
// stage again on it (or on a snapshot of it) goes on exactly as if it had not stopped (for the
// isotropic compression with affine_velocity_given set).
using StageProgress = std::function<void(double fraction_done)>;

// unloaded: the relaxation of a repulsive packing whose rods all ended at or beyond the edge of
// each other's range and came to rest (see relax()).
enum class StageStop {
  fluid_solid_transition,
  relaxed,
  unloaded,
  target_stress_reached,
  strain_reached,
  top_wall_free,
  step_cap
};

struct StageReport {
  std::uint64_t steps = 0;          // time steps this stage ran
  double vertical_stress_pa = 0.0;  // top wall, at the end
  double bottom_stress_pa = 0.0;    // bottom wall, at the end
  double horizontal_stress_pa = 0.0; // right wall, at the end
  double void_ratio = 0.0;          // at the end, from the exact solid area
  StageStop stop = StageStop::relaxed;
  std::string why;                  // the criterion met, with its numbers
};

// A stage reached its step cap before its stop criterion; report() says where it was.
class StageError : public std::runtime_error {
public:
  StageError(const std::string& message, StageReport report)
      : std::runtime_error(message), report_(std::move(report)) {}
  const StageReport& report() const { return report_; }

private:
  StageReport report_;
};

struct IsotropicCompressionSettings {
  // Inward speed of the top and right walls. The thesis gives none; at 5 m/s (0.26 nm per step)
  // a 30-rod specimen prepares in seconds (docs/specimen-preparation.md for the rate dependence).
  double wall_speed_m_s = 5.0;
  // None by default: a drag slows the rods below the affine velocity they were given, the walls
  // catch up and the gas piles up at them (docs/specimen-preparation.md). The thesis is silent.
  double background_damping_kg_s = 0.0;
  double interactions_per_rod = 3.0;         // transition: mean rods each rod interacts with
  // Of the box (GasSettings::height_to_width): the right wall moves at wall_speed_m_s divided by
  // it, so that width and height shrink at the same strain rate and the box keeps its shape.
  double height_to_width = 1.0;
  std::uint64_t check_interval_steps = 200;
  std::uint64_t max_steps = 50'000'000;
  // True when going on with a compression that was abandoned part-way: the rods carry the affine
  // velocity already, and must not get it twice.
  bool affine_velocity_given = false;
};

struct RelaxationSettings {
  double background_damping_kg_s = 3.16e-9; // Table 3.1
  double kinetic_to_elastic = 1e-5;         // thesis 3.4.1: five orders of magnitude
  // A packing held apart by repulsion alone (charges of one sign: alkaline, face-to-face): its
  // stored energy counts the Coulombian potential, and the stage also ends once the packing has
  // let go of its load and is at rest (StageStop::unloaded; stage_helpers.hpp). Refused for a
  // packing with the Coulombian term off or charges of both signs.
  bool repulsive_packing = false;
  std::uint64_t check_interval_steps = 200;
  std::uint64_t max_steps = 50'000'000;
};

struct OneDimensionalSettings {
  double target_stress_pa = 0.0;
  double wall_step_m = 1.6e-11;               // top wall travel per time step (thesis: 1.6e-5 um)
  double background_damping_kg_s = 3.16e-10;  // Table 3.1
  // Coulombian forces of pairs that do not touch as an impulse every this many steps
  // (System::set_far_coulomb_interval; 1: every step). The stage sets it and restores the
  // previous value when it ends.
  std::uint32_t far_coulomb_every_steps = 1;
  std::uint64_t progress_interval_steps = 1000;
  std::uint64_t max_steps = 500'000'000;
  // Unloading also stops once the top wall has touched nothing for this many steps in a row: a
  // cohesive specimen wedged between the side walls can keep the bottom wall loaded above the
  // target for ever, and moving the top wall further away unloads nothing. The default, 2.6 us,
  // is several shear-wave transits of a 300-rod specimen (about 115 um at >= 100 m/s).
  std::uint64_t free_wall_steps = 50'000;
};

// The stress a 1-D stage compares with its target: the lower of the top and bottom wall stresses
// when loading, the higher when unloading, so the load has crossed the whole specimen.
inline double controlled_stress_pa(double top_pa, double bottom_pa, bool loading) {
  return loading ? std::min(top_pa, bottom_pa) : std::max(top_pa, bottom_pa);
}

// A laterally periodic specimen (generate_gas with GasSettings::laterally_periodic, or
// make_laterally_periodic) has no right wall: its periodic width shrinks at the same strain rate
// as the height instead (System::deform_periodic_box, every step), and sigma_xx of the particle
// average stands for the right wall's stress in the transition criterion.
// Progress estimate: the interactions per rod over the transition value. Throws StageError at
// the step cap, and std::runtime_error when the box has become smaller than the rods' area
// before the transition (a box too narrow for its rods to reach the criterion: 12 short rods in a
// box 3 times taller than wide stack up in a column with 2.5 partners each, measured).
StageReport compress_isotropically(System<2>& system, const IsotropicCompressionSettings& settings,
                                   const StageProgress& progress = {});

// True when the Coulombian term is on and no pair of spheres attracts (charges of one sign): a
// packing that RelaxationSettings::repulsive_packing suits.
template <int D> bool is_repulsive_packing(const System<D>& system);

// Stops when kinetic < kinetic_to_elastic x stored energy (StageStop::relaxed), or, for a repulsive
// packing (settings.repulsive_packing), when stored and kinetic energy are both below
// kinetic_to_elastic x kCoul delta*^2 / 2, one pair's Coulombian energy at contact
// (StageStop::unloaded: the rods ended at or beyond the edge of each other's range, at rest).
// Throws StageError at the step cap.
// Progress estimate: how far log(kinetic / elastic) has come from its start towards the target.
StageReport relax(System<2>& system, const RelaxationSettings& settings, const StageProgress& progress = {});

// The top wall moves down (load) or up (unload) until the stresses on the top AND the bottom wall
// are >= (load) or <= (unload) the target, checked every step, then stops: the top wall alone
// reaches a target within a few steps, on its own contacts, long before the load has crossed the
// specimen. Throws std::invalid_argument when the target is not above the lower (load) / below
// the higher (unload) of the two current stresses, is negative or not finite, or the wall step
// is not positive. Unloading also stops (StageStop::top_wall_free) when the top wall has touched
// nothing for settings.free_wall_steps steps, the bottom wall still above the target; `why` says
// what the bottom wall carries. Progress estimate: the stress change done so far.
StageReport load_to_stress(System<2>& system, const OneDimensionalSettings& settings,
                           const StageProgress& progress = {});
StageReport unload_to_stress(System<2>& system, const OneDimensionalSettings& settings,
                             const StageProgress& progress = {});

} // namespace benderlab::dem
