#pragma once
// A 3-D cube of spheres with periodic boundaries on all axes, the thesis' Appendix B specimen
// (8.2: 400 repulsive spheres, isotropic compression at a constant strain rate, relaxation, 1-D
// compression in z). The box itself deforms (System::deform_periodic_box), so there are no walls
// and the specimen stays homogeneous. docs/periodic-cell.md gives the choices and the results.
//
// Stresses come from the particle-in-volume average over the cell (measurements.hpp
// average_stress, compression positive); the void ratio is the cell volume over the spheres'
// volume, minus one (contact overlaps are counted twice: the lens volumes sum to about
// pi R E_spring / kn, 3e-5 of the solid volume of the Appendix B cell at its 16,000 J transition
// and 5e-3 at 2.5e6 J, where e reads about 0.007 low; at equal spring energy the bias is equal).
#include "benderlab/dem/interaction_parameters.hpp"
#include "benderlab/dem/stages.hpp"
#include "benderlab/dem/system.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <string>

namespace benderlab::dem {

struct SphereCellSettings {
  int sphere_count = 400;           // thesis 8.2
  double radius_m = 1.0;            // of every sphere, or the largest with smallest_radius_m
  // > 0: radii drawn from a Fuller distribution between this and radius_m: the mass finer than
  // diameter d goes as (d / d_max)^fuller_exponent (0.5: Fuller and Thompson's ideal grading).
  double smallest_radius_m = 0.0;
  double fuller_exponent = 0.5;
  double density_kg_m3 = 0.238732414637843; // 3 / (4 pi): a sphere of R = 1 m weighs 1 kg
  int charge = -1;                  // of every sphere: thesis 8.2, "all negatively charged"
  double void_ratio = 20.0;         // the gas: cell volume / solid volume - 1
  double gap_m = -1.0;              // smallest surface gap at placement; < 0: the Coulombian range
  std::uint64_t seed = 1;
  int attempts_per_sphere = 100000; // rejection-sampling cap before giving up with an error
};

// The gas: spheres at rest, uniformly at random (rejection sampling, largest first) in a periodic
// cube whose side gives the void ratio. The same settings give the same scene. Throws
// std::invalid_argument naming the setting out of range, or when a sphere cannot be placed.
SceneState<3> generate_sphere_cell(const InteractionParameters& parameters, const SphereCellSettings& settings);

// Cell volume / sum of the sphere volumes - 1.
double cell_void_ratio(const System<3>& system);

struct CellState {
  double void_ratio = 0.0;
  Eigen::Matrix3d stress_pa = Eigen::Matrix3d::Zero(); // total average stress, compression positive
  double spring_energy_j = 0.0;      // normal + tangential + rolling springs of the contacts
  double coulomb_energy_j = 0.0;     // the ramp potential of the long-range term
  double kinetic_energy_j = 0.0;
  double contacts_per_sphere = 0.0;  // mechanical coordination number, 2 contacts / spheres
  double long_range_per_sphere = 0.0; // charged pairs within the range, not touching
};
CellState measure_cell(const System<3>& system);

struct CellReport {
  std::uint64_t steps = 0;
  CellState state;                   // at the end
  StageStop stop = StageStop::relaxed;
  std::string why;
};

struct CellIsotropicSettings {
  // True strain rate of each side, compression positive. At 0.1 / s the uncharged 400-sphere cell
  // reaches the target only dynamically (it falls to 1,600 J on relaxing); at 0.01 / s it keeps it.
  double strain_rate_1_s = 0.01;
  // The thesis' gas-solid transition (8.2.2): elastic energy ~16000 in MercuryDPM units (J here,
  // with its k = 1e6 N/m and R = 1 m), where the uncharged cell has a coordination of ~5.5.
  double spring_energy_target_j = 16000.0;
  double background_damping_kg_s = 0.0;
  std::uint64_t check_interval_steps = 200;
  std::uint64_t max_steps = 50'000'000;
};

struct CellOedometerSettings {
  double strain_rate_1_s = 0.01;           // true strain rate of the height, compression positive
  double vertical_strain = 0.1;            // total: the height ends at (1 - this) x its start
  double background_damping_kg_s = 0.0;
  std::uint64_t sample_interval_steps = 1000;
  std::uint64_t max_steps = 50'000'000;    // the strain must be reached within it
};

// Called with the system between steps, for recording a time series.
using CellSampler = std::function<void(const System<3>& system)>;

// All sides shrink at the strain rate until the contacts' spring energy reaches the target.
// Progress estimate: the solid fraction over 0.64 (random close packing). Throws std::runtime_error
// at the step cap, and when the solid fraction passes 1 before the target.
CellReport compress_cell_isotropically(System<3>& system, const CellIsotropicSettings& settings,
                                       const StageProgress& progress = {}, const CellSampler& sample = {});

// The box held, until translational kinetic / spring energy < the target (as stages.hpp relax,
// without the spin: rattlers that touch nothing keep theirs; with settings.repulsive_packing also
// its unloaded ending); `sample` is called at every check. Throws std::runtime_error at the step cap.
CellReport relax_cell(System<3>& system, const RelaxationSettings& settings, const StageProgress& progress = {},
                      const CellSampler& sample = {});

// The height (z) shrinks at the strain rate, the sides held, until the vertical strain is reached
// (1-D compression); `sample` is called every sample_interval_steps and at the end. Throws
// std::invalid_argument, before any step, when that takes more than max_steps.
CellReport compress_cell_vertically(System<3>& system, const CellOedometerSettings& settings,
                                    const StageProgress& progress = {}, const CellSampler& sample = {});

} // namespace benderlab::dem
