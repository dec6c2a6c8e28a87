#pragma once
// A DEM run: spheres, bonds and walls in a box, advanced by velocity Verlet.
//   v(t + dt/2) = v(t) + dt/2 F(t)/m;  x(t + dt) = x(t) + dt v(t + dt/2)
//   F(t + dt) from x(t + dt) and v(t + dt/2);  v(t + dt) = v(t + dt/2) + dt/2 F(t + dt)/m
// (and the same for rotations). Forces are summed in a fixed order, so a run is deterministic for
// a given thread count.
#include "benderlab/dem/bond.hpp"
#include "benderlab/dem/box.hpp"
#include "benderlab/dem/contact_features.hpp"
#include "benderlab/dem/contact_history.hpp"
#include "benderlab/dem/energies.hpp"
#include "benderlab/dem/interaction_parameters.hpp"
#include "benderlab/dem/neighbour_list.hpp"
#include "benderlab/dem/particles.hpp"
#include "benderlab/dem/time_step.hpp"
#include "benderlab/dem/wall.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace benderlab::dem {

struct SystemSettings {
  double time_step_s = 0.0;          // 0: time_step_fraction x the shortest collision time
  double time_step_fraction = 0.02;
  double skin_m = 0.0;               // 0: 0.2 x the largest radius
  int threads = 1;                   // OpenMP threads for the force loop
};

// Contact history of a sphere near a wall.
template <int D> struct WallContacts {
  std::vector<std::uint32_t> sphere; // candidates, increasing
  std::vector<Vec<D>> tangential_spring_m;
  std::vector<Vec<D>> rolling_spring_m;
};

// Everything a run needs to continue: what a snapshot stores.
template <int D> struct SceneState {
  Box<D> box;
  InteractionParameters parameters;
  Particles<D> particles;
  std::vector<Bond> bonds;
  std::vector<Vec<D>> bond_tangential_spring_m; // one per bond, or empty (unloaded)
  std::vector<Vec<D>> bond_rolling_spring_m;
  std::vector<Wall<D>> walls;
  std::vector<PairHistory<D>> pair_history;
  std::vector<WallHistory<D>> wall_history;
  double time_s = 0.0;
  std::uint64_t step = 0;
  // True when particles.force/torque already hold F(t) from the run that wrote this state (a
  // snapshot); a new scene computes them, which loads the springs by one step.
  bool forces_current = false;
};

template <int D> class System {
public:
  // Validates the scene (throws std::invalid_argument naming the offending item) and chooses the
  // time step (throws when the requested one is unstable).
  System(SceneState<D> state, SystemSettings settings);

  void step();
  void run(std::uint64_t steps);

  // The full state including contact history, as a snapshot stores it.
  SceneState<D> state() const;
  const Box<D>& box() const { return state_.box; }
  const InteractionParameters& parameters() const { return state_.parameters; }
  const Particles<D>& particles() const { return state_.particles; }
  const std::vector<Wall<D>>& walls() const { return state_.walls; }
  const std::vector<Bond>& bonds() const { return state_.bonds; }
  const std::vector<Vec<D>>& bond_tangential_springs() const { return state_.bond_tangential_spring_m; }
  const std::vector<Vec<D>>& bond_rolling_springs() const { return state_.bond_rolling_spring_m; }
  Wall<D>& wall(std::size_t index) { return state_.walls.at(index); }
  double time_s() const { return state_.time_s; }
  std::uint64_t step_count() const { return state_.step; }
  double time_step_s() const { return time_step_.time_step_s; }
  const TimeStepChoice& time_step() const { return time_step_; }
  const ContactFeatures& sphere_features() const { return sphere_features_; }
  const ContactFeatures& wall_features() const { return wall_features_; }
  const NeighbourList<D>& neighbours() const { return neighbours_; }
  const std::vector<WallContacts<D>>& wall_contacts() const { return wall_contacts_; }
  std::uint64_t neighbour_rebuilds() const { return rebuilds_; }

  Energies energies() const;
  // Sphere-sphere and sphere-wall contacts with overlap > 0, bonds not counted.
  std::size_t mechanical_contact_count() const;

  // Moves sphere velocities (e.g. to start a collision); the next step uses them.
  Particles<D>& mutable_particles() { return state_.particles; }
  // Stages change the drag between them (Table 3.1: 3.16e-9 kg/s to relax, 3.16e-10 to compress).
  // Throws std::invalid_argument for a negative or non-finite value, or one that makes the step
  // unstable.
  void set_background_damping(double kg_s);

  // The Coulombian forces of pairs that do not touch only every `steps` steps, as an impulse of
  // `steps` times the force (impulse multiple time stepping, as r-RESPA); between impulses only
  // the pairs that may touch (NeighbourList::near) are visited. In a dense clay most listed pairs
  // are out of touch, and their force is the soft Coulombian ramp. 1 (the default) computes every
  // force at every step. Throws std::invalid_argument for 0, or (with charges) for an interval
  // longer than far_interval_fraction of the Coulombian ramp's collision time.
  void set_far_coulomb_interval(std::uint32_t steps);
  // Throws as set_far_coulomb_interval would, changing nothing.
  void check_far_coulomb_interval(std::uint32_t steps) const;
  std::uint32_t far_coulomb_interval() const { return far_coulomb_every_steps_; }
  static constexpr double far_interval_fraction = 0.1;

  // A homogeneous strain increment of the periodic box (docs/periodic-cell.md): each axis a is
  // stretched by strain[a] (dL / L; negative compresses) about the box centre, and every rod, or
  // lone sphere, is moved rigidly with the affine displacement at its centre of mass, so bonds are
  // not stretched. Velocities are left as they are: they stay the motion relative to the affine
  // field, and the contact forces see the deformation through the changed separations only (a
  // choice that is exact in the limit of slow deformation; see the doc). Throws
  // std::invalid_argument, changing nothing, for a non-finite strain, one <= -1, one on an axis
  // that is not periodic, or one that would make a periodic axis shorter than two neighbour
  // cut-offs. The neighbour list is rebuilt at the next step() when the deformation, added to the
  // drift, could have brought an unlisted pair within range (measurements before that step use
  // the current list, which holds every pair within the skin of the last rebuild).
  void deform_periodic_box(const Vec<D>& strain);

private:
  void validate_scene() const;
  void rebuild_neighbours();
  void restore_history();
  void compute_forces();
  void kick_and_drift();
  void kick();
  [[noreturn]] void report_instability(std::uint32_t sphere, const std::string& what) const;

  SceneState<D> state_;
  SystemSettings settings_;
  ContactFeatures sphere_features_;
  ContactFeatures wall_features_;
  TimeStepChoice time_step_;
  NeighbourSearchSettings search_;
  NeighbourList<D> neighbours_;
  std::vector<WallContacts<D>> wall_contacts_;
  std::vector<Vec<D>> reference_position_; // at the last rebuild
  std::vector<double> reference_wall_offset_;
  double largest_drift_sq_ = 0.0;          // since the last rebuild, m^2
  // Since the last rebuild: how much box deformation may have changed a listed pair's separation
  // (sum of the largest |strain| times the longest listed separation), m.
  double affine_stretch_m_ = 0.0;
  std::vector<std::vector<Vec<D>>> thread_force_;   // per extra thread
  std::vector<std::vector<Spin<D>>> thread_torque_;
  std::vector<std::vector<Vec<D>>> thread_coulomb_force_; // per thread, Coulomb-only pairs; empty without charges
  std::uint32_t far_coulomb_every_steps_ = 1;
  std::vector<std::vector<BondRun>> thread_bond_runs_; // the bonds of each thread, as chain runs
  std::uint64_t rebuilds_ = 0;
};

extern template class System<2>;
extern template class System<3>;

} // namespace benderlab::dem
