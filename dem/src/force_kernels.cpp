#include "force_kernels.hpp"

#include "compiled_for.hpp"
#include "contact_point.hpp"
#include "lanes.hpp"

#include <algorithm>
#include <cmath>

namespace benderlab::dem {
namespace {

// A listed pair within reach, found by the first pass of pair_kernel.
// The vector first: after the two indices it would start at byte 16 (its alignment), and the
// entry would take 48 bytes instead of 32 for D = 2.
template <int D> struct PairInReach {
  Vec<D> separation_m;   // x_i - x_j, minimum image
  double distance_sq_m2;
  std::uint32_t sphere;  // i
  std::uint32_t listed;  // its index k in the neighbour list (partner j, history)
};

// Listed pairs per batch: the entries (8 kB each way for D = 2) stay in the L1 cache between passes.
constexpr std::uint32_t pairs_per_batch = 256;

// Two passes over batches of listed pairs: all of them (AllPairs), or only the near ones, those
// that may touch, at the steps between the impulses of the Coulombian forces of pairs that do not
// touch (System::set_far_coulomb_interval). The first pass sorts the pairs into touching ones
// and, with charges and AllPairs, ones within the Coulombian range only, and clears the history
// of all that do not touch, without a branch on the data: whether a listed pair touches is a coin
// toss in a dense packing, and branches on it (and on the end of each sphere's short list) were
// mispredicted about twice per sphere and step (cachegrind's branch model: 3.8 M -> 0.5 M on the
// 5,700-sphere granular comparison). The second pass applies the law to each class in a flat loop.
// Each pair adds its force to both spheres in the sink: touching pairs of a batch in list order,
// then the others into the sink's separate Coulomb-only sums, so each sum runs in list order
// whatever the batches.
template <int D, bool Periodic, bool Tangential, bool Rolling, bool Charges, bool AllPairs>
BENDERLAB_INLINE void pair_loop(const PairLoop<D>& loop, ForceSink<D> sink) {
  constexpr bool coulomb_only_pairs = Charges && AllPairs;
  const Particles<D>& p = *loop.particles;
  NeighbourList<D>& list = *loop.list;
  // Copies, not references: the force stores below could alias them and force reloads.
  const ContactParameters contact = loop.parameters->sphere_contact;
  const MinimumImage<D> image(*loop.box);
  const double coulomb_k = loop.parameters->coulomb.stiffness_n_m;
  const double range = Charges ? loop.parameters->coulomb.range_m : 0.0;
  Vec<D>* tangential = Tangential ? list.tangential_spring_m.data() : nullptr;
  Vec<D>* rolling = Rolling ? list.rolling_spring_m.data() : nullptr;
  // Array pointers as locals, so that the force stores cannot make them reloads.
  const Vec<D>* const position = p.position.data();
  const Vec<D>* const velocity = p.velocity.data();
  const Spin<D>* const spin = p.angular_velocity.data();
  const double* const radius = p.radius.data();
  const std::uint32_t* const near = list.near.data();
  const std::uint32_t* const partner = list.partner.data();
  const std::uint32_t* const owner = list.owner.data();

  PairInReach<D> touching[pairs_per_batch];
  PairInReach<D> coulomb_only[coulomb_only_pairs ? pairs_per_batch : 1];
  const std::uint32_t* const first = AllPairs ? list.first.data() : list.near_first.data();
  const std::uint32_t pairs_end = first[loop.end_sphere];
  for (std::uint32_t batch_first = first[loop.first_sphere]; batch_first < pairs_end;
       batch_first += pairs_per_batch) {
    // Pass 1: the next pairs in list order.
    const std::uint32_t batch_end = std::min(pairs_end, batch_first + pairs_per_batch);
    std::uint32_t touching_count = 0;
    std::uint32_t coulomb_count = 0;
    for (std::uint32_t m = batch_first; m < batch_end; ++m) {
      const std::uint32_t k = AllPairs ? m : near[m];
      const std::uint32_t i = owner[k];
      const std::uint32_t j = partner[k];
      Vec<D> d = position[i] - position[j];
      if constexpr (Periodic) d = image(d);
      const double touch = radius[i] + radius[j];
      const double distance_sq = d.squaredNorm();
      const bool touches = distance_sq < touch * touch;
      touching[touching_count] = {d, distance_sq, i, k};
      touching_count += static_cast<std::uint32_t>(touches);
      if constexpr (coulomb_only_pairs) {
        const double reach = touch + range;
        const bool within = distance_sq < reach * reach;
        coulomb_only[coulomb_count] = {d, distance_sq, i, k};
        coulomb_count += static_cast<std::uint32_t>(within) & static_cast<std::uint32_t>(!touches);
      }
      // 1 or 0: a multiplication, not a branch (a pair that does not touch keeps no history)
      const double keep = static_cast<double>(touches);
      if constexpr (Tangential) tangential[k] *= keep;
      if constexpr (Rolling) rolling[k] *= keep;
    }
    // Pass 2: the law on each class.
    for (std::uint32_t b = 0; b < touching_count; ++b) {
      const PairInReach<D>& pair = touching[b];
      const std::uint32_t i = pair.sphere;
      const std::uint32_t j = partner[pair.listed];
      const double distance = std::sqrt(pair.distance_sq_m2);
      double extra = 0.0;
      if constexpr (Charges) {
        const double product = static_cast<double>(p.charge[i] * p.charge[j]);
        extra = coulomb_force(radius[i] + radius[j] - distance, product, coulomb_k, range);
      }
      const ContactPoint<D> c = sphere_contact_point<OneContact<D>>(pair.separation_m, distance, radius[i], radius[j],
                                                        velocity[i], velocity[j], spin[i], spin[j]);
      const ContactResponse<D> r = contact_response<Tangential, Rolling>(
          c, contact, extra, loop.dt_s, Tangential ? &tangential[pair.listed] : nullptr,
          Rolling ? &rolling[pair.listed] : nullptr);
      sink.force[i] += r.force_on_i;
      sink.force[j] -= r.force_on_i;
      if constexpr (Tangential || Rolling) {
        sink.torque[i] += r.torque_on_i;
        sink.torque[j] += r.torque_on_j;
      }
    }
    // Coulomb-only pairs: in 2-D four at a time for the square root and the division (the chain
    // of latency a pair's force waits on), then added one by one in list order.
    std::uint32_t b = 0;
    if constexpr (coulomb_only_pairs && D == 2) {
      for (; b + lane_count <= coulomb_count; b += lane_count) {
        Lanes distance_sq;
        Lanes touch;
        Lanes product;
        for (int lane = 0; lane < lane_count; ++lane) {
          const PairInReach<D>& pair = coulomb_only[b + static_cast<std::uint32_t>(lane)];
          const std::uint32_t i = pair.sphere;
          const std::uint32_t j = partner[pair.listed];
          distance_sq[lane] = pair.distance_sq_m2;
          touch[lane] = radius[i] + radius[j];
          product[lane] = static_cast<double>(p.charge[i] * p.charge[j]);
        }
        const Lanes distance = square_root(distance_sq);
        const Lanes scale = coulomb_force(Lanes(touch - distance), product, coulomb_k, range) / distance;
        for (int lane = 0; lane < lane_count; ++lane) {
          const PairInReach<D>& pair = coulomb_only[b + static_cast<std::uint32_t>(lane)];
          const Vec<D> f = scale[lane] * pair.separation_m;
          sink.coulomb_force[pair.sphere] += f;
          sink.coulomb_force[partner[pair.listed]] -= f;
        }
      }
    }
    for (; b < coulomb_count; ++b) {
      const PairInReach<D>& pair = coulomb_only[b];
      const std::uint32_t i = pair.sphere;
      const std::uint32_t j = partner[pair.listed];
      const double distance = std::sqrt(pair.distance_sq_m2);
      const double product = static_cast<double>(p.charge[i] * p.charge[j]);
      const double magnitude = coulomb_force(radius[i] + radius[j] - distance, product, coulomb_k, range);
      const Vec<D> f = (magnitude / distance) * pair.separation_m;
      sink.coulomb_force[i] += f;
      sink.coulomb_force[j] -= f;
    }
  }
}

template <int D, bool Periodic, bool Tangential, bool Rolling, bool Charges, bool AllPairs>
void pair_kernel(const PairLoop<D>& loop, ForceSink<D> sink) {
  pair_loop<D, Periodic, Tangential, Rolling, Charges, AllPairs>(loop, sink);
}

#ifdef BENDERLAB_LANES_AVX2
template <bool Periodic, bool Tangential, bool Rolling, bool Charges, bool AllPairs>
BENDERLAB_LANES_AVX2 void pair_kernel_avx2(const PairLoop<2>& loop, ForceSink<2> sink) {
  pair_loop<2, Periodic, Tangential, Rolling, Charges, AllPairs>(loop, sink);
}
#endif

// A history spring of contact k, or none when the law does not use it.
template <int D> Vec<D>* spring_of(std::vector<Vec<D>>& springs, std::size_t k) {
  return springs.empty() ? nullptr : &springs[k];
}

} // namespace

// Without charges the near pairs are all the listed pairs (the list reaches the skin only), and
// the AllPairs instance serves both.
template <int D> PairKernel<D> select_pair_kernel(bool periodic, const ContactFeatures& features, bool all_pairs) {
#ifdef BENDERLAB_LANES_AVX2
  if constexpr (D == 2) {
    if (cpu_has_avx2()) {
      return compiled_for(
          []<bool Periodic, bool Tangential, bool Rolling, bool Charges, bool AllPairs>() {
            return &pair_kernel_avx2<Periodic, Tangential, Rolling, Charges, AllPairs || !Charges>;
          },
          periodic, features.tangential, features.rolling, features.charges, all_pairs);
    }
  }
#endif
  return compiled_for(
      []<bool Periodic, bool Tangential, bool Rolling, bool Charges, bool AllPairs>() {
        return &pair_kernel<D, Periodic, Tangential, Rolling, Charges, AllPairs || !Charges>;
      },
      periodic, features.tangential, features.rolling, features.charges, all_pairs);
}

template <int D>
void add_wall_forces(const Particles<D>& p, const ContactParameters& contact,
                     const ContactFeatures& features, double time_s, std::vector<Wall<D>>& walls,
                     std::vector<WallContacts<D>>& contacts, double dt_s, ForceSink<D> sink) {
  for (std::size_t w = 0; w < walls.size(); ++w) {
    Wall<D>& wall = walls[w];
    WallContacts<D>& near = contacts[w];
    const double wall_speed = wall.velocity_at(time_s);
    wall.force_n.setZero();
    for (std::size_t k = 0; k < near.sphere.size(); ++k) {
      const std::uint32_t i = near.sphere[k];
      const double gap = wall.normal.dot(p.position[i]) - wall.offset_m;
      if (gap >= p.radius[i]) {
        if (features.tangential) near.tangential_spring_m[k].setZero();
        if (features.rolling) near.rolling_spring_m[k].setZero();
        continue;
      }
      const ContactPoint<D> c =
          wall_contact_point<D>(wall.normal, gap, p.radius[i], p.velocity[i], p.angular_velocity[i], wall_speed);
      const ContactResponse<D> r = contact_response_for(features, c, contact, 0.0, dt_s,
                                                        spring_of(near.tangential_spring_m, k),
                                                        spring_of(near.rolling_spring_m, k));
      sink.force[i] += r.force_on_i;
      sink.torque[i] += r.torque_on_i;
      wall.force_n -= r.force_on_i;
    }
  }
}

template PairKernel<2> select_pair_kernel<2>(bool, const ContactFeatures&, bool);
template PairKernel<3> select_pair_kernel<3>(bool, const ContactFeatures&, bool);
template void add_wall_forces(const Particles<2>&, const ContactParameters&, const ContactFeatures&, double,
                              std::vector<Wall<2>>&, std::vector<WallContacts<2>>&, double, ForceSink<2>);
template void add_wall_forces(const Particles<3>&, const ContactParameters&, const ContactFeatures&, double,
                              std::vector<Wall<3>>&, std::vector<WallContacts<3>>&, double, ForceSink<3>);

} // namespace benderlab::dem
