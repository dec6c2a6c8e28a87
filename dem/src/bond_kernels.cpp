#include "bond_kernels.hpp"

#include "compiled_for.hpp"
#include "contact_point.hpp"
#include "lanes.hpp"

namespace benderlab::dem {

std::vector<BondRun> bond_runs(const std::vector<Bond>& bonds, const std::vector<std::uint32_t>& which) {
  std::vector<BondRun> runs;
  for (const std::uint32_t b : which) {
    const Bond& bond = bonds[b];
    if (!runs.empty()) {
      BondRun& run = runs.back();
      const bool chain = bonds[run.first_bond].second == run.first_sphere + 1;
      const bool next = b == run.first_bond + run.count && bond.first == run.first_sphere + run.count &&
                        bond.second == bond.first + 1;
      if (chain && next) {
        ++run.count;
        continue;
      }
    }
    runs.push_back({b, 1, bond.first});
  }
  return runs;
}

namespace {

// What every bond of a loop reads, as locals (the force stores could alias members).
template <int D> struct BondInputs {
  const Vec<D>* position;
  const Vec<D>* velocity;
  const Spin<D>* spin;
  const double* radius;
  const Bond* bonds;
  ContactParameters contact;
  double pull_n; // the constant pull -kn delta_bond, an extra normal force
  MinimumImage<D> image;
};

// One bond: returns false, adding nothing, if its spheres no longer overlap.
template <int D, bool Periodic, bool Tangential, bool Rolling>
BENDERLAB_INLINE bool one_bond(const BondInputs<D>& in, const BondLoop<D>& loop, std::uint32_t b,
                               ForceSink<D> sink) {
  const std::uint32_t i = in.bonds[b].first;
  const std::uint32_t j = in.bonds[b].second;
  Vec<D> d = in.position[i] - in.position[j];
  if constexpr (Periodic) d = in.image(d);
  const double distance = d.norm();
  if (!(distance < in.radius[i] + in.radius[j])) return false;
  const ContactPoint<D> c = sphere_contact_point<OneContact<D>>(d, distance, in.radius[i], in.radius[j],
                                                                in.velocity[i], in.velocity[j], in.spin[i], in.spin[j]);
  const ContactResponse<D> r =
      contact_response<Tangential, Rolling>(c, in.contact, in.pull_n, loop.dt_s,
                                            Tangential ? &loop.tangential_spring_m[b] : nullptr,
                                            Rolling ? &loop.rolling_spring_m[b] : nullptr);
  sink.force[i] += r.force_on_i;
  sink.force[j] -= r.force_on_i;
  if constexpr (Tangential || Rolling) {
    sink.torque[i] += r.torque_on_i;
    sink.torque[j] += r.torque_on_j;
  }
  return true;
}

// What a chain's last bond so far owes its second sphere, which the next bond of the chain also
// touches: that sphere's sum must take the two in bond order, as one_bond would. Both are kept as
// what that sphere subtracts (the force on the first sphere, minus the torque on the second), so
// that "nothing yet" is +0, and x - 0 is x, also for x = -0.
struct ChainCarry {
  double force_x = 0.0; // the last bond's force on its first sphere (its second gets minus that)
  double force_z = 0.0;
  double minus_torque = 0.0; // minus its torque on its second sphere
};

// Four bonds of a chain, b0 + k joining spheres s0 + k and s0 + k + 1 (k = 0..3), each lane doing
// one_bond's arithmetic. Sphere s0 + 4's share is left in the carry. Returns the first lane whose
// spheres no longer overlap (adding nothing), or lane_count.
template <bool Periodic, bool Tangential, bool Rolling>
BENDERLAB_INLINE int four_bonds(const BondInputs<2>& in, const BondLoop<2>& loop, std::uint32_t b0,
                                std::uint32_t s0, ForceSink<2> sink, ChainCarry& carry) {
  LaneVec2 d = load_lanes(in.position, s0) - load_lanes(in.position, s0 + 1);
  if constexpr (Periodic) d = {in.image.along(0, d.x), in.image.along(1, d.z)};
  const Lanes distance = square_root(d.squaredNorm());
  const Lanes radius_i = load_lanes(in.radius, s0);
  const Lanes radius_j = load_lanes(in.radius, s0 + 1);
  const LaneMask apart = ~(distance < radius_i + radius_j); // or not finite
  if (any(apart)) {
    int k = 0;
    while (apart[k] == 0) ++k;
    return k;
  }
  const ContactPointOf<BondLanes> c = sphere_contact_point<BondLanes>(
      d, distance, radius_i, radius_j, load_lanes(in.velocity, s0), load_lanes(in.velocity, s0 + 1),
      load_lanes(in.spin, s0), load_lanes(in.spin, s0 + 1));
  LaneVec2 tangential{};
  LaneVec2 rolling{};
  if constexpr (Tangential) tangential = load_lanes(loop.tangential_spring_m, b0);
  if constexpr (Rolling) rolling = load_lanes(loop.rolling_spring_m, b0);
  const ContactResponseOf<BondLanes> r =
      contact_response<Tangential, Rolling>(c, in.contact, in.pull_n, loop.dt_s, &tangential, &rolling);
  if constexpr (Tangential) store_lanes(tangential, loop.tangential_spring_m, b0);
  if constexpr (Rolling) store_lanes(rolling, loop.rolling_spring_m, b0);
  // Sphere s0 + k takes bond k - 1's share (as its second sphere) and then bond k's (as its first).
  const LaneVec2& f = r.force_on_i;
  const LaneVec2 earlier{shift_in(carry.force_x, f.x), shift_in(carry.force_z, f.z)};
  store_lanes((load_lanes(sink.force, s0) - earlier) + f, sink.force, s0);
  carry.force_x = f.x[3];
  carry.force_z = f.z[3];
  if constexpr (Tangential || Rolling) {
    const Lanes& tj = r.torque_on_j;
    const Lanes minus_earlier = shift_in(carry.minus_torque, -tj);
    const Lanes torque = (load_lanes(sink.torque, s0) - minus_earlier) + r.torque_on_i;
    store_lanes(torque, sink.torque, s0);
    carry.minus_torque = -tj[3];
  }
  return lane_count;
}

template <int D, bool Periodic, bool Tangential, bool Rolling>
BENDERLAB_INLINE std::optional<std::size_t> bond_loop(const BondLoop<D>& loop, ForceSink<D> sink) {
  const Particles<D>& p = *loop.particles;
  const ContactParameters& contact = loop.parameters->sphere_contact;
  const BondInputs<D> in{p.position.data(),
                         p.velocity.data(),
                         p.angular_velocity.data(),
                         p.radius.data(),
                         loop.bonds->data(),
                         contact,
                         -contact.normal_stiffness_n_m * loop.parameters->bond_rest_overlap_m,
                         MinimumImage<D>(*loop.box)};
  for (const BondRun& run : *loop.runs) {
    std::uint32_t done = 0;
    if constexpr (D == 2) {
      ChainCarry carry;
      for (; done + lane_count <= run.count; done += lane_count) {
        const int lanes_done = four_bonds<Periodic, Tangential, Rolling>(in, loop, run.first_bond + done,
                                                                         run.first_sphere + done, sink, carry);
        if (lanes_done < lane_count) return run.first_bond + done + static_cast<std::uint32_t>(lanes_done);
      }
      if (done > 0) {
        // The last block's share of its last sphere, before the bonds that follow it.
        Vec<2>& next_force = sink.force[run.first_sphere + done];
        next_force = {next_force.x() - carry.force_x, next_force.y() - carry.force_z};
        if constexpr (Tangential || Rolling) sink.torque[run.first_sphere + done] -= carry.minus_torque;
      }
    }
    for (; done < run.count; ++done) {
      const std::uint32_t b = run.first_bond + done;
      if (!one_bond<D, Periodic, Tangential, Rolling>(in, loop, b, sink)) return b;
    }
  }
  return std::nullopt;
}

template <int D, bool Periodic, bool Tangential, bool Rolling>
std::optional<std::size_t> bond_kernel(const BondLoop<D>& loop, ForceSink<D> sink) {
  return bond_loop<D, Periodic, Tangential, Rolling>(loop, sink);
}

#ifdef BENDERLAB_LANES_AVX2
template <bool Periodic, bool Tangential, bool Rolling>
BENDERLAB_LANES_AVX2 std::optional<std::size_t> bond_kernel_avx2(const BondLoop<2>& loop, ForceSink<2> sink) {
  return bond_loop<2, Periodic, Tangential, Rolling>(loop, sink);
}
#endif

} // namespace

template <int D> BondKernel<D> select_bond_kernel(bool periodic, const ContactFeatures& features) {
#ifdef BENDERLAB_LANES_AVX2
  if constexpr (D == 2) {
    if (cpu_has_avx2()) {
      return compiled_for([]<bool Periodic, bool Tangential, bool Rolling>() {
                            return &bond_kernel_avx2<Periodic, Tangential, Rolling>;
                          },
                          periodic, features.tangential, features.rolling);
    }
  }
#endif
  return compiled_for([]<bool Periodic, bool Tangential, bool Rolling>() {
                        return &bond_kernel<D, Periodic, Tangential, Rolling>;
                      },
                      periodic, features.tangential, features.rolling);
}

template BondKernel<2> select_bond_kernel<2>(bool, const ContactFeatures&);
template BondKernel<3> select_bond_kernel<3>(bool, const ContactFeatures&);

} // namespace benderlab::dem
