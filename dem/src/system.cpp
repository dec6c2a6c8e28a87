#include "benderlab/dem/system.hpp"

#include "benderlab/dem/run_errors.hpp"
#include "bond_kernels.hpp"
#include "force_kernels.hpp"
#include "verlet_passes.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace benderlab::dem {
namespace {

template <int D> void require_sizes(const Particles<D>& p) {
  const std::size_t n = p.size();
  const bool consistent = p.velocity.size() == n && p.force.size() == n && p.angular_velocity.size() == n &&
                          p.torque.size() == n && p.radius.size() == n && p.mass.size() == n &&
                          p.inverse_mass.size() == n && p.inverse_inertia.size() == n && p.rod.size() == n &&
                          p.charge.size() == n;
  if (!consistent) throw std::invalid_argument("scene: particle arrays differ in length");
  if (n == 0) throw std::invalid_argument("scene: no spheres");
}

// Contact history for the candidate spheres of one wall, carried from the previous candidates.
template <int D> void carry_wall_history(const WallContacts<D>& old, WallContacts<D>& fresh) {
  std::size_t a = 0;
  for (std::size_t b = 0; b < fresh.sphere.size(); ++b) {
    while (a < old.sphere.size() && old.sphere[a] < fresh.sphere[b]) ++a;
    if (a == old.sphere.size()) break;
    if (old.sphere[a] != fresh.sphere[b]) continue;
    if (!fresh.tangential_spring_m.empty()) fresh.tangential_spring_m[b] = old.tangential_spring_m[a];
    if (!fresh.rolling_spring_m.empty()) fresh.rolling_spring_m[b] = old.rolling_spring_m[a];
  }
}

// Threads take blocks of spheres in turn (block b goes to thread b mod T): the work of a dense
// and a loose region is shared, and the split does not depend on the neighbour list, so a
// restarted run adds its forces in the same order.
constexpr std::uint32_t spheres_per_block = 256;

int this_thread() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

template <int D> VerletArrays<D> verlet_arrays(Particles<D>& p, const std::vector<Vec<D>>& reference_position) {
  return {p.velocity.data(), p.position.data(),     p.angular_velocity.data(), p.force.data(),
          p.torque.data(),   p.inverse_mass.data(), p.inverse_inertia.data(),  reference_position.data()};
}

} // namespace

template <int D>
System<D>::System(SceneState<D> state, SystemSettings settings)
    : state_(std::move(state)), settings_(settings) {
  validate_scene();
  const auto& p = state_.parameters;
  const bool charged = std::any_of(state_.particles.charge.begin(), state_.particles.charge.end(),
                                   [](std::int8_t q) { return q != 0; });
  sphere_features_ = features_for_spheres(p.sphere_contact, p.coulomb, charged);
  wall_features_ = features_for_walls(p.wall_contact);
  time_step_ = choose_time_step(state_.particles,
                                {&p, sphere_features_, wall_features_, !state_.walls.empty(), !state_.bonds.empty()},
                                settings_.time_step_s, settings_.time_step_fraction);
  search_.interaction_range_m = sphere_features_.charges ? p.coulomb.range_m : 0.0;
  search_.skin_m = settings_.skin_m > 0.0 ? settings_.skin_m : 0.2 * state_.particles.largest_radius();
  search_.keep_tangential_history = sphere_features_.tangential;
  search_.keep_rolling_history = sphere_features_.rolling;
  const std::size_t bonds = state_.bonds.size();
  if (state_.bond_tangential_spring_m.empty()) state_.bond_tangential_spring_m.assign(bonds, Vec<D>::Zero());
  if (state_.bond_rolling_spring_m.empty()) state_.bond_rolling_spring_m.assign(bonds, Vec<D>::Zero());
  for (auto& x : state_.particles.position) wrap_into_box(state_.box, x);

  const auto extra_threads = static_cast<std::size_t>(settings_.threads - 1);
  thread_force_.assign(extra_threads, std::vector<Vec<D>>(state_.particles.size()));
  thread_torque_.assign(extra_threads, std::vector<Spin<D>>(state_.particles.size()));
  if (sphere_features_.charges) {
    thread_coulomb_force_.assign(static_cast<std::size_t>(settings_.threads),
                                 std::vector<Vec<D>>(state_.particles.size()));
  }
  // Bonds are shared out by their first sphere; any fixed split keeps a thread count deterministic.
  std::vector<std::vector<std::uint32_t>> thread_bonds(static_cast<std::size_t>(settings_.threads));
  for (std::uint32_t b = 0; b < bonds; ++b) {
    const std::uint32_t block = state_.bonds[b].first / spheres_per_block;
    thread_bonds[block % static_cast<std::uint32_t>(settings_.threads)].push_back(b);
  }
  thread_bond_runs_.clear();
  for (const auto& which : thread_bonds) thread_bond_runs_.push_back(bond_runs(state_.bonds, which));

  rebuild_neighbours();
  restore_history();
  if (!state_.forces_current) compute_forces();
  state_.forces_current = true;
}

template <int D> void System<D>::set_background_damping(double kg_s) {
  InteractionParameters changed = state_.parameters;
  changed.background_damping_kg_s = kg_s;
  validate(changed, !state_.walls.empty());
  // The drag enters the stability limit: the current step must stay below it.
  choose_time_step(state_.particles,
                   {&changed, sphere_features_, wall_features_, !state_.walls.empty(), !state_.bonds.empty()},
                   time_step_.time_step_s, settings_.time_step_fraction);
  state_.parameters = changed;
}

template <int D> void System<D>::set_far_coulomb_interval(std::uint32_t steps) {
  check_far_coulomb_interval(steps);
  far_coulomb_every_steps_ = steps;
}

template <int D> void System<D>::check_far_coulomb_interval(std::uint32_t steps) const {
  if (steps < 1) throw std::invalid_argument("far Coulombian forces: the interval must be at least 1 step, got 0");
  if (steps > 1 && sphere_features_.charges) {
    const auto ramp = std::find_if(time_step_.interactions.begin(), time_step_.interactions.end(),
                                   [](const InteractionStiffness& e) { return e.name == "Coulombian ramp"; });
    const double limit_s = far_interval_fraction * ramp->collision_time_s;
    const double interval_s = static_cast<double>(steps) * time_step_.time_step_s;
    if (interval_s > limit_s) {
      std::ostringstream msg;
      msg << "far Coulombian forces every " << steps << " steps: " << interval_s << " s is more than "
          << far_interval_fraction << " x the collision time of the Coulombian ramp (" << ramp->collision_time_s
          << " s); at most " << static_cast<std::uint64_t>(limit_s / time_step_.time_step_s) << " steps";
      throw std::invalid_argument(msg.str());
    }
  }
}

template <int D> void System<D>::validate_scene() const {
  const SceneState<D>& s = state_;
  require_sizes(s.particles);
  validate(s.parameters, !s.walls.empty());
  const std::size_t n = s.particles.size();
  for (int a = 0; a < D; ++a) {
    const auto axis = static_cast<std::size_t>(a);
    if (s.box.periodic[axis] && !(s.box.upper_m[a] > s.box.lower_m[a])) {
      throw std::invalid_argument("scene: periodic axis " + std::to_string(a) + " needs upper > lower");
    }
  }
  for (std::size_t b = 0; b < s.bonds.size(); ++b) {
    const Bond& bond = s.bonds[b];
    const bool in_range = bond.first < n && bond.second < n && bond.first != bond.second;
    if (!in_range || s.particles.rod[bond.first] == no_rod ||
        s.particles.rod[bond.first] != s.particles.rod[bond.second]) {
      throw std::invalid_argument("scene: bond " + std::to_string(b) + " (" + std::to_string(bond.first) + ", " +
                                  std::to_string(bond.second) + ") must join two different spheres of one rod");
    }
  }
  const auto history_size_ok = [&](std::size_t size) { return size == 0 || size == s.bonds.size(); };
  if (!history_size_ok(s.bond_tangential_spring_m.size()) || !history_size_ok(s.bond_rolling_spring_m.size())) {
    throw std::invalid_argument("scene: bond history must have one entry per bond");
  }
  for (const auto& wall : s.walls) {
    validate(wall);
    for (int a = 0; a < D; ++a) {
      if (s.box.periodic[static_cast<std::size_t>(a)] && wall.normal[a] != 0.0) {
        throw std::invalid_argument("wall '" + wall.name + "' faces periodic axis " + std::to_string(a));
      }
    }
  }
  if (settings_.threads < 1) throw std::invalid_argument("threads must be at least 1");
#ifndef _OPENMP
  if (settings_.threads > 1) throw std::invalid_argument("this build has no OpenMP: use one thread");
#else
  // More threads than processors only wait for each other (and a huge count exhausts libgomp).
  if (settings_.threads > omp_get_num_procs()) {
    throw std::invalid_argument("threads = " + std::to_string(settings_.threads) + " exceeds the " +
                                std::to_string(omp_get_num_procs()) + " processors of this machine");
  }
#endif
  if (!(settings_.skin_m >= 0.0) || !std::isfinite(settings_.skin_m)) {
    throw std::invalid_argument("neighbour skin must be finite and >= 0 m");
  }
}

template <int D> void System<D>::rebuild_neighbours() {
  build_neighbour_list(state_.box, state_.particles, search_, neighbours_);
  const Particles<D>& p = state_.particles;
  std::vector<WallContacts<D>> fresh(state_.walls.size());
  for (std::size_t w = 0; w < state_.walls.size(); ++w) {
    const Wall<D>& wall = state_.walls[w];
    for (std::uint32_t i = 0; i < p.size(); ++i) {
      if (wall.normal.dot(p.position[i]) - wall.offset_m < p.radius[i] + search_.skin_m) {
        fresh[w].sphere.push_back(i);
      }
    }
    fresh[w].tangential_spring_m.assign(wall_features_.tangential ? fresh[w].sphere.size() : 0, Vec<D>::Zero());
    fresh[w].rolling_spring_m.assign(wall_features_.rolling ? fresh[w].sphere.size() : 0, Vec<D>::Zero());
    if (w < wall_contacts_.size()) carry_wall_history(wall_contacts_[w], fresh[w]);
  }
  wall_contacts_ = std::move(fresh);
  reference_position_ = p.position;
  reference_wall_offset_.clear();
  for (const auto& wall : state_.walls) reference_wall_offset_.push_back(wall.offset_m);
  largest_drift_sq_ = 0.0;
  affine_stretch_m_ = 0.0;
  ++rebuilds_;
}

template <int D> void System<D>::restore_history() {
  for (const auto& h : state_.pair_history) {
    const auto begin = neighbours_.partner.begin() + neighbours_.first.at(h.first);
    const auto end = neighbours_.partner.begin() + neighbours_.first.at(h.first + 1);
    const auto it = std::lower_bound(begin, end, h.second);
    if (it == end || *it != h.second) {
      throw std::invalid_argument("contact history for spheres " + std::to_string(h.first) + " and " +
                                  std::to_string(h.second) + ", which are not neighbours");
    }
    const auto k = static_cast<std::size_t>(it - neighbours_.partner.begin());
    if (sphere_features_.tangential) neighbours_.tangential_spring_m[k] = h.tangential_spring_m;
    if (sphere_features_.rolling) neighbours_.rolling_spring_m[k] = h.rolling_spring_m;
  }
  for (const auto& h : state_.wall_history) {
    WallContacts<D>& near = wall_contacts_.at(h.wall);
    const auto it = std::lower_bound(near.sphere.begin(), near.sphere.end(), h.sphere);
    if (it == near.sphere.end() || *it != h.sphere) {
      throw std::invalid_argument("contact history for sphere " + std::to_string(h.sphere) + " on wall " +
                                  std::to_string(h.wall) + ", which is not near it");
    }
    const auto k = static_cast<std::size_t>(it - near.sphere.begin());
    if (wall_features_.tangential) near.tangential_spring_m[k] = h.tangential_spring_m;
    if (wall_features_.rolling) near.rolling_spring_m[k] = h.rolling_spring_m;
  }
  state_.pair_history.clear();
  state_.wall_history.clear();
}

template <int D> void System<D>::compute_forces() {
  Particles<D>& p = state_.particles;
  const double dt = time_step_.time_step_s;
  const auto clear = [](std::vector<Vec<D>>& force, std::vector<Spin<D>>& torque) {
    std::fill(force.begin(), force.end(), Vec<D>::Zero());
    std::fill(torque.begin(), torque.end(), zero_spin<D>());
  };
  // The Coulombian forces of pairs that do not touch come as impulses: every
  // far_coulomb_every_steps_ steps, that many times the force (docs/dem-engine.md). Between
  // impulses only the near pairs are visited.
  const bool charges = !thread_coulomb_force_.empty();
  const bool impulse = charges && state_.step % far_coulomb_every_steps_ == 0;
  const PairKernel<D> kernel = select_pair_kernel<D>(state_.box.any_periodic(), sphere_features_, impulse);
  const BondKernel<D> bond_kernel = select_bond_kernel<D>(state_.box.any_periodic(), sphere_features_);
  const auto n = static_cast<std::uint32_t>(p.size());
  const int threads = settings_.threads;
  // Pairs, then bonds, of one thread into one sink; returns a failed bond, if any.
  const auto pairs_and_bonds = [&](std::uint32_t t, ForceSink<D> sink) {
    const auto stride = spheres_per_block * static_cast<std::uint32_t>(threads);
    for (std::uint32_t first = t * spheres_per_block; first < n; first += stride) {
      const std::uint32_t end = std::min(n, first + spheres_per_block);
      kernel({&state_.box, &p, &state_.parameters, &neighbours_, dt, first, end}, sink);
    }
    if (thread_bond_runs_[t].empty()) return std::optional<std::size_t>{};
    return bond_kernel({&state_.box, &p, &state_.parameters, &state_.bonds, &thread_bond_runs_[t],
                        state_.bond_tangential_spring_m.data(), state_.bond_rolling_spring_m.data(), dt},
                       sink);
  };
  const auto coulomb_sums = [&](std::uint32_t t) {
    if (!impulse) return static_cast<Vec<D>*>(nullptr);
    std::vector<Vec<D>>& sums = thread_coulomb_force_[t];
    std::fill(sums.begin(), sums.end(), Vec<D>::Zero());
    return sums.data();
  };
  // Then, sphere by sphere, in a fixed order: the other threads' sums and every thread's
  // Coulomb-only sums (thread 0's first, times the impulse's steps), and the background drag -c v.
  const double background = state_.parameters.background_damping_kg_s;
  const double impulse_steps = static_cast<double>(far_coulomb_every_steps_);
  const auto finish_spheres = [&](std::uint32_t first, std::uint32_t end) {
    Vec<D>* const force = p.force.data();
    Spin<D>* const torque = p.torque.data();
    const Vec<D>* const velocity = p.velocity.data();
    const Vec<D>* const coulomb = impulse ? thread_coulomb_force_[0].data() : nullptr;
    for (std::uint32_t i = first; i < end; ++i) {
      Vec<D> f = force[i];
      if (impulse) f += impulse_steps * coulomb[i];
      for (std::size_t extra = 0; extra < thread_force_.size(); ++extra) {
        f += thread_force_[extra][i];
        if (impulse) f += impulse_steps * thread_coulomb_force_[extra + 1][i];
        torque[i] += thread_torque_[extra][i];
      }
      if (background > 0.0) f -= background * velocity[i];
      force[i] = f;
    }
  };
  std::optional<std::size_t> failed;
  if (threads == 1) {
    clear(p.force, p.torque);
    failed = pairs_and_bonds(0, {p.force.data(), p.torque.data(), coulomb_sums(0)});
    finish_spheres(0, n);
  } else {
    std::vector<std::optional<std::size_t>> failed_in(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
    {
      const auto t = static_cast<std::uint32_t>(this_thread());
      // Thread 0 sums into the particles' arrays, the others into their own; each clears its own.
      auto& force = t == 0 ? p.force : thread_force_[t - 1];
      auto& torque = t == 0 ? p.torque : thread_torque_[t - 1];
      clear(force, torque);
      failed_in[t] = pairs_and_bonds(t, {force.data(), torque.data(), coulomb_sums(t)});
#pragma omp barrier
      const std::uint32_t count = static_cast<std::uint32_t>(threads);
      finish_spheres(n / count * t + std::min(t, n % count), n / count * (t + 1) + std::min(t + 1, n % count));
    }
    for (const auto& f : failed_in) {
      if (f && (!failed || *f < *failed)) failed = f;
    }
  }
  if (failed) {
    const Bond& b = state_.bonds[*failed];
    std::ostringstream msg;
    msg << "bond " << *failed << " between spheres " << b.first << " and " << b.second << " of rod "
        << p.rod[b.first] << " separated: the pull kn * delta_bond = "
        << state_.parameters.sphere_contact.normal_stiffness_n_m * state_.parameters.bond_rest_overlap_m
        << " N was exceeded (rods do not break in this model; the loading is too violent for the bonds)";
    report_instability(b.first, msg.str());
  }
  // The walls last: few spheres touch them, so this serial part is short.
  const ForceSink<D> sink{p.force.data(), p.torque.data()};
  if (!state_.walls.empty()) {
    add_wall_forces(p, state_.parameters.wall_contact, wall_features_, state_.time_s - 0.5 * dt, state_.walls,
                    wall_contacts_, dt, sink);
  }
}

// The first half kick and the drift in one pass over the spheres. A sphere that moves too far or
// becomes non-finite is reported after the loop (the lowest such index, whatever the threads).
template <int D> void System<D>::kick_and_drift() {
  const Particles<D>& p = state_.particles;
  const double dt = time_step_.time_step_s;
  const double step_limit_sq = 0.25 * search_.skin_m * search_.skin_m;
  const VerletArrays<D> arrays = verlet_arrays(state_.particles, reference_position_);
  const auto n = static_cast<std::int64_t>(p.size());
  DriftOutcome outcome{largest_drift_sq_, n};
  // Small scenes step in well under a microsecond: one thread skips OpenMP altogether.
  const int threads = settings_.threads;
  if (threads == 1) {
    outcome = kick_and_drift_range(arrays, 0, n, dt, step_limit_sq, state_.box, outcome);
  } else {
    double largest = outcome.largest_drift_sq_m2;
    std::int64_t first_bad = n;
#pragma omp parallel num_threads(threads) reduction(max : largest) reduction(min : first_bad)
    {
      const std::int64_t t = omp_get_thread_num(), count = omp_get_num_threads();
      const DriftOutcome part = kick_and_drift_range(arrays, n * t / count, n * (t + 1) / count, dt, step_limit_sq,
                                                     state_.box, {largest, n});
      largest = std::max(largest, part.largest_drift_sq_m2);
      first_bad = std::min(first_bad, part.first_bad);
    }
    outcome = {largest, first_bad};
  }
  const std::int64_t first_bad = outcome.first_bad;
  if (first_bad < n) {
    const auto i = static_cast<std::uint32_t>(first_bad);
    const double move = dt * p.velocity[i].norm();
    std::ostringstream msg;
    if (std::isfinite(move)) {
      msg << "moved " << move << " m in one step (speed " << move / dt << " m/s), more than half the neighbour skin";
    } else {
      msg << "has a non-finite velocity or force";
    }
    report_instability(i, msg.str());
  }
  largest_drift_sq_ = outcome.largest_drift_sq_m2;
}

// The second half kick, once the new forces are known.
template <int D> void System<D>::kick() {
  const VerletArrays<D> arrays = verlet_arrays(state_.particles, reference_position_);
  const auto n = static_cast<std::int64_t>(state_.particles.size());
  const double dt = time_step_.time_step_s;
  const int threads = settings_.threads;
  if (threads == 1) {
    half_kick_range(arrays, 0, n, dt);
  } else {
#pragma omp parallel num_threads(threads)
    {
      const std::int64_t t = omp_get_thread_num(), count = omp_get_num_threads();
      half_kick_range(arrays, n * t / count, n * (t + 1) / count, dt);
    }
  }
}

template <int D> void System<D>::step() {
  const double dt = time_step_.time_step_s;
  kick_and_drift();
  double wall_shift = 0.0;
  for (std::size_t w = 0; w < state_.walls.size(); ++w) {
    state_.walls[w].advance(state_.time_s, dt);
    wall_shift = std::max(wall_shift, std::abs(state_.walls[w].offset_m - reference_wall_offset_[w]));
  }
  state_.time_s += dt;
  ++state_.step;
  // A pair's separation changes by at most twice the largest drift plus the affine stretch; the
  // list holds while that stays below the skin.
  if (std::sqrt(largest_drift_sq_) + wall_shift + 0.5 * affine_stretch_m_ >= 0.5 * search_.skin_m) {
    rebuild_neighbours();
  }
  compute_forces();
  kick();
}

template <int D> void System<D>::run(std::uint64_t steps) {
  for (std::uint64_t s = 0; s < steps; ++s) step();
}

template <int D> void System<D>::report_instability(std::uint32_t sphere, const std::string& what) const {
  const InteractionStiffness& stiffest = time_step_.interactions[time_step_.stiffest];
  const double ratio = time_step_.time_step_s / stiffest.critical_time_step_s;
  std::ostringstream msg;
  msg << "run stopped at step " << state_.step << " (t = " << state_.time_s << " s): sphere " << sphere;
  if (state_.particles.rod[sphere] != no_rod) msg << " (rod " << state_.particles.rod[sphere] << ")";
  msg << " " << what << ". The time step " << time_step_.time_step_s << " s is " << ratio
      << " of the stability limit of the " << stiffest.name << "; ";
  if (ratio > 0.5) {
    msg << "likely cause: the time step is too close to that limit";
  } else {
    msg << "likely cause: a contact overloaded (spheres started deeply overlapped, a wall moved too fast for "
           "the contact stiffness, or a force parameter is far off)";
  }
  throw InstabilityError(msg.str(), state_.step, sphere);
}

template <int D> SceneState<D> System<D>::state() const {
  SceneState<D> s = state_;
  const auto n = static_cast<std::uint32_t>(state_.particles.size());
  const bool tangential = sphere_features_.tangential;
  const bool rolling = sphere_features_.rolling;
  for (std::uint32_t i = 0; i < n && (tangential || rolling); ++i) {
    for (std::uint32_t k = neighbours_.first[i]; k < neighbours_.first[i + 1]; ++k) {
      PairHistory<D> h;
      h.first = i;
      h.second = neighbours_.partner[k];
      if (tangential) h.tangential_spring_m = neighbours_.tangential_spring_m[k];
      if (rolling) h.rolling_spring_m = neighbours_.rolling_spring_m[k];
      if (!h.tangential_spring_m.isZero(0.0) || !h.rolling_spring_m.isZero(0.0)) s.pair_history.push_back(h);
    }
  }
  for (std::size_t w = 0; w < wall_contacts_.size(); ++w) {
    const WallContacts<D>& near = wall_contacts_[w];
    for (std::size_t k = 0; k < near.sphere.size(); ++k) {
      WallHistory<D> h;
      h.wall = static_cast<std::uint32_t>(w);
      h.sphere = near.sphere[k];
      if (wall_features_.tangential) h.tangential_spring_m = near.tangential_spring_m[k];
      if (wall_features_.rolling) h.rolling_spring_m = near.rolling_spring_m[k];
      if (!h.tangential_spring_m.isZero(0.0) || !h.rolling_spring_m.isZero(0.0)) s.wall_history.push_back(h);
    }
  }
  return s;
}

template class System<2>;
template class System<3>;

} // namespace benderlab::dem
