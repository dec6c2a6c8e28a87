// The compression pipeline on the reduced water pH 4 scene (12 rods of 7 spheres): the milestones
// come in path order with the states the stages stopped at, the records follow the scene's cadence,
// and the Cc / Cs fits are least-squares lines through the recorded points of each leg.
#include <catch2/catch.hpp>

#include "benderlab/dem/measurements.hpp"
#include "benderlab/dem/specimen.hpp"
#include "benderlab/experiments/compression_run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

using namespace benderlab;
using experiments::CompressionRecord;
using experiments::LegDirection;

namespace {

const std::filesystem::path reduced_scene = std::filesystem::path(BENDERLAB_TEST_DATA_DIR).parent_path().parent_path() /
                                            "experiments" / "compression" / "reduced_water_ph4.toml";

struct Seen {
  std::string name;
  std::uint64_t step;
  double void_ratio;
};

// Slope of the least-squares line e(log10 sigma) through the points with sigma in [low, high],
// written out here so the fit is checked against the normal equations, not against itself.
double least_squares_index(const std::vector<CompressionRecord>& points, double low, double high) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const CompressionRecord& r : points) {
    if (r.vertical_stress_pa < low || r.vertical_stress_pa > high) continue;
    const double x = std::log10(r.vertical_stress_pa);
    n += 1, sx += x, sy += r.void_ratio, sxx += x * x, sxy += x * r.void_ratio;
  }
  return -(n * sxy - sx * sy) / (n * sxx - sx * sx);
}

} // namespace

TEST_CASE("a compression run passes its milestones in path order with their states", "[experiments][compression]") {
  const experiments::CompressionScene scene = experiments::load_compression_scene(reduced_scene);
  std::vector<Seen> seen;
  std::vector<std::string> stages;
  const auto result = experiments::run_compression(
      scene,
      [&](const std::string& stage, double fraction) {
        CHECK(fraction >= 0.0);
        CHECK(fraction <= 1.0);
        if (stages.empty() || stages.back() != stage) stages.push_back(stage);
      },
      [&](const experiments::Milestone& m, const dem::System<2>& system) {
        seen.push_back({m.name, system.step_count(), dem::void_ratio(system.particles(), dem::box_area_m2(system))});
      });

  const std::vector<std::string> expected{"preparation", "hold_20kPa", "load_1_40kPa", "unload_1_10kPa", "load_2_80kPa"};
  REQUIRE(seen.size() == expected.size());
  REQUIRE(result.milestones.size() == expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    INFO(expected[k]);
    CHECK(seen[k].name == expected[k]);
    CHECK(result.milestones[k].name == expected[k]);
    const CompressionRecord& r = result.records[result.milestones[k].record];
    CHECK(r.step == seen[k].step); // the record is the state handed to the callback
    CHECK(r.void_ratio == seen[k].void_ratio);
  }
  CHECK(stages == std::vector<std::string>{"isotropic_compression", "relaxation", "load_1_40kPa", "unload_1_10kPa",
                                           "load_2_80kPa"});
  CHECK(result.initial_void_ratio == result.records[result.milestones[0].record].void_ratio);

  // The stages stop once both walls have passed the target (dem/stages.hpp).
  const auto at = [&](std::size_t k) { return result.records[result.milestones[k].record]; };
  CHECK(std::min(at(1).top_stress_pa, at(1).bottom_stress_pa) >= 20e3);
  CHECK(std::min(at(2).top_stress_pa, at(2).bottom_stress_pa) >= 40e3);
  CHECK(std::max(at(3).top_stress_pa, at(3).bottom_stress_pa) <= 10e3);
  CHECK(std::min(at(4).top_stress_pa, at(4).bottom_stress_pa) >= 80e3);
  // The top wall moves down on loading and up on unloading: e follows.
  CHECK(at(2).void_ratio < at(0).void_ratio);
  CHECK(at(3).void_ratio > at(2).void_ratio);
  CHECK(at(4).void_ratio < at(3).void_ratio);

  // Records in step order, never further apart within a leg than the scene asks.
  for (std::size_t k = 1; k < result.records.size(); ++k) {
    CHECK(result.records[k].step >= result.records[k - 1].step);
    if (result.records[k].stage.rfind("load", 0) == 0 || result.records[k].stage.rfind("unload", 0) == 0) {
      CHECK(result.records[k].step - result.records[k - 1].step <= scene.record_every_steps);
    }
  }
}

TEST_CASE("a compression run fits Cc and Cs over each leg's recorded stresses", "[experiments][compression]") {
  const experiments::CompressionScene scene = experiments::load_compression_scene(reduced_scene);
  const auto result = experiments::run_compression(scene);
  REQUIRE(result.fits.size() == scene.path.size());
  std::size_t start = result.milestones[0].record;
  double peak_pa = 0.0;
  for (std::size_t k = 0; k < scene.path.size(); ++k) {
    const experiments::LegFit& fit = result.fits[k];
    INFO(fit.leg << ": " << fit.why_not);
    CHECK(fit.leg == experiments::leg_name(scene.path, k));
    CHECK(fit.direction == scene.path[k].direction);
    REQUIRE(fit.fitted);
    std::vector<CompressionRecord> leg{result.records[start]};
    for (std::size_t r = start + 1; r < result.records.size() && result.records[r].stage == fit.leg; ++r) {
      leg.push_back(result.records[r]);
    }
    start += leg.size() - 1;
    double lowest_positive = std::numeric_limits<double>::infinity(), highest = 0.0;
    for (const CompressionRecord& r : leg) {
      if (r.vertical_stress_pa > 0.0) lowest_positive = std::min(lowest_positive, r.vertical_stress_pa);
      highest = std::max(highest, r.vertical_stress_pa);
    }
    CHECK(fit.high_pa == highest);
    if (k == 2) {
      CHECK(fit.low_pa > peak_pa); // the reload passes the first peak: its virgin part only
    } else {
      CHECK(fit.low_pa == lowest_positive);
    }
    CHECK(fit.index == Approx(least_squares_index(leg, fit.low_pa, fit.high_pa)).epsilon(1e-9));
    peak_pa = std::max(peak_pa, leg.back().vertical_stress_pa);
  }
}

TEST_CASE("a compression run refuses a Coulombian impulse interval too long for its specimen before any stage",
          "[experiments][compression]") {
  experiments::CompressionScene scene = experiments::load_compression_scene(reduced_scene);
  REQUIRE(scene.oedometer.far_coulomb_every_steps > 1); // the reduced scene uses the impulses
  scene.oedometer.far_coulomb_every_steps = 1000;       // 5e-8 s, past a tenth of the ramp's collision time
  bool any_stage = false;
  CHECK_THROWS_WITH(experiments::run_compression(scene, [&](const std::string&, double) { any_stage = true; }),
                    Catch::Contains("reduced_water_ph4.toml: [oedometer] far_coulomb_every_steps: far Coulombian "
                                    "forces every 1000 steps") &&
                        Catch::Contains("at most"));
  CHECK_FALSE(any_stage);
}
