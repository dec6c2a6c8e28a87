#include <catch2/catch.hpp>

#include "benderlab/models/unsaturated_cases.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

using namespace benderlab::models;

// The qualitative statements of thesis §2.6, on each soil's loop: dry from 0 to the reversal
// suction, wet back, compare G0 at the same suctions (400 intervals).
//   stiffer on wetting: G0 wetting > G0 drying at every suction strictly inside the loop.
//   stiffer on drying:  G0 drying > G0 wetting at every suction above sigma_i^m (where, the
//                       thesis explains, the bulk-water stress s exceeds the meniscus one), and
//                       on average over the loop.
//   monotonic:          G0 never decreases with suction along drying; non-monotonic: it falls
//                       by at least 1 % from a peak.
namespace {

std::vector<HysteresisPoint> loop_of(const DiscussionCase& soil) {
  return hysteresis_loop(soil.soil, soil.reversal_suction_pa, 400);
}

bool wetting_stiffer_everywhere(const std::vector<HysteresisPoint>& loop) {
  for (std::size_t i = 1; i + 1 < loop.size(); ++i)
    if (!(loop[i].wetting.g0_pa > loop[i].drying.g0_pa)) return false;
  return true;
}

bool drying_stiffer_above(const std::vector<HysteresisPoint>& loop, double suction_pa) {
  for (std::size_t i = 0; i + 1 < loop.size(); ++i)
    if (loop[i].suction_pa > suction_pa && !(loop[i].drying.g0_pa > loop[i].wetting.g0_pa))
      return false;
  return true;
}

double mean_drying_minus_wetting(const std::vector<HysteresisPoint>& loop) {
  double sum = 0.0;
  for (const HysteresisPoint& p : loop) sum += p.drying.g0_pa - p.wetting.g0_pa;
  return sum / static_cast<double>(loop.size());
}

bool drying_never_decreases(const std::vector<HysteresisPoint>& loop) {
  for (std::size_t i = 1; i < loop.size(); ++i)
    if (loop[i].drying.g0_pa < loop[i - 1].drying.g0_pa) return false;
  return true;
}

double largest_drying_drop(const std::vector<HysteresisPoint>& loop) {
  double peak = 0.0, drop = 0.0;
  for (const HysteresisPoint& p : loop) {
    peak = std::max(peak, p.drying.g0_pa);
    drop = std::max(drop, (peak - p.drying.g0_pa) / peak);
  }
  return drop;
}

void check_stiffer_on_wetting_and_monotonic(const DiscussionCase& soil) {
  INFO("soil " << soil.name);
  const auto loop = loop_of(soil);
  CHECK(wetting_stiffer_everywhere(loop));
  CHECK(drying_never_decreases(loop));
}

void check_stiffer_on_drying_and_non_monotonic(const DiscussionCase& soil) {
  INFO("soil " << soil.name);
  const auto loop = loop_of(soil);
  CHECK(drying_stiffer_above(loop, soil.soil.g0.meniscus_stress_pa));
  CHECK(mean_drying_minus_wetting(loop) > 0.0);
  CHECK_FALSE(drying_never_decreases(loop));
  CHECK(largest_drying_drop(loop) >= 0.01);
}

double residual_saturation(const DiscussionCase& soil) {
  return soil.soil.retention.theta_residual / soil.soil.porosity;
}

} // namespace

TEST_CASE("soil A is stiffer on wetting with G0 monotonic in suction (Figure 2.14b)", "[cases]") {
  check_stiffer_on_wetting_and_monotonic(soil_a());
}

TEST_CASE("soil B is stiffer on drying with G0 non-monotonic in suction (Figure 2.14b)",
          "[cases]") {
  check_stiffer_on_drying_and_non_monotonic(soil_b());
}

TEST_CASE("soil C is stiffer on wetting with G0 monotonic in suction (Figure 2.15b)", "[cases]") {
  check_stiffer_on_wetting_and_monotonic(soil_c());
}

TEST_CASE("soil D is stiffer on drying with G0 non-monotonic in suction (Figure 2.15b)",
          "[cases]") {
  check_stiffer_on_drying_and_non_monotonic(soil_d());
}

// §2.6.1: same kn0 and sigma_i^m, same residual saturation reached at the end of drying, B's
// curves spread over a wider suction range, and (Figure 2.14c) only B's loop reaches suctions
// above sigma_i^m.
TEST_CASE("soils A and B differ only in the breadth of their retention curves", "[cases]") {
  const DiscussionCase a = soil_a(), b = soil_b();
  CHECK(a.soil.g0.kn0 == b.soil.g0.kn0);
  CHECK(a.soil.g0.meniscus_stress_pa == b.soil.g0.meniscus_stress_pa);
  CHECK(residual_saturation(a) == residual_saturation(b));
  for (const DiscussionCase* soil : {&a, &b}) {
    const double sr_end = drying_state(soil->soil, soil->reversal_suction_pa).degree_of_saturation;
    CHECK(sr_end - residual_saturation(*soil) < 0.02);
  }
  // Suction range over which drying takes Sr from 0.9 to 0.2: wider for B, in kPa and in decades.
  const auto suction_at = [](const DiscussionCase& soil, double sr) {
    double lo = 0.0, hi = soil.reversal_suction_pa;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (drying_state(soil.soil, mid).degree_of_saturation > sr ? lo : hi) = mid;
    }
    return lo;
  };
  CHECK(suction_at(b, 0.2) - suction_at(b, 0.9) > suction_at(a, 0.2) - suction_at(a, 0.9));
  CHECK(suction_at(b, 0.2) / suction_at(b, 0.9) > suction_at(a, 0.2) / suction_at(a, 0.9));
  CHECK(a.reversal_suction_pa <= a.soil.g0.meniscus_stress_pa);
  CHECK(b.reversal_suction_pa > b.soil.g0.meniscus_stress_pa);
}

// §2.6.2: the same retention curves and kn0; sigma_i^m = 30 kPa for C and 5 kPa for D.
TEST_CASE("soils C and D differ only in their meniscus stress of 30 and 5 kPa", "[cases]") {
  const DiscussionCase c = soil_c(), d = soil_d();
  CHECK(c.soil.g0.meniscus_stress_pa == 30e3);
  CHECK(d.soil.g0.meniscus_stress_pa == 5e3);
  CHECK(c.soil.g0.kn0 == d.soil.g0.kn0);
  CHECK(c.soil.retention.drying.alpha_per_pa == d.soil.retention.drying.alpha_per_pa);
  CHECK(c.soil.retention.drying.n == d.soil.retention.drying.n);
  CHECK(c.soil.retention.wetting.alpha_per_pa == d.soil.retention.wetting.alpha_per_pa);
  CHECK(c.soil.retention.wetting.n == d.soil.retention.wetting.n);
  CHECK(c.soil.retention.wetting_shift_pa == d.soil.retention.wetting_shift_pa);
  CHECK(c.reversal_suction_pa == d.reversal_suction_pa);
  CHECK(c.reversal_suction_pa <= c.soil.g0.meniscus_stress_pa);
}
