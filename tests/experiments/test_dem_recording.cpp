// Recording the Appendix B two-sphere runs: contact times, overlaps and forces against the
// analytic motion of two 1 kg spheres under the linear contact law and the Coulombian ramp.
#include <catch2/catch.hpp>

#include "benderlab/experiments/dem_recording.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace benderlab;

namespace {

const std::filesystem::path appendix_b =
    std::filesystem::path(BENDERLAB_TEST_DATA_DIR).parent_path().parent_path() / "experiments" / "appendix_b";

// The head-on pair of a scene in its relative coordinate: reduced mass, closing speed, gap.
struct Pair {
  double reduced_mass_kg;
  double closing_speed_m_s;
  double gap_m;
  double charge_product;
  dem::InteractionParameters parameters;
};

Pair pair_of(const experiments::DemScene& scene) {
  const auto& s = std::get<dem::SceneState<3>>(scene.state);
  const auto& p = s.particles;
  return {p.mass[0] * p.mass[1] / (p.mass[0] + p.mass[1]), (p.velocity[0] - p.velocity[1]).norm(),
          (p.position[1] - p.position[0]).norm() - p.radius[0] - p.radius[1],
          static_cast<double>(p.charge[0] * p.charge[1]), s.parameters};
}

// Free flight to the edge of the range, then u = r - gap obeys m u'' = -+ kCoul u: a sine for a
// repulsive pair, a hyperbolic sine for an attractive one, until u reaches the range (contact).
double analytic_contact_time_s(const Pair& pair) {
  const double range = pair.parameters.coulomb.range_m;
  const double free_flight = (pair.gap_m - range) / pair.closing_speed_m_s;
  const double omega = std::sqrt(pair.parameters.coulomb.stiffness_n_m / pair.reduced_mass_kg);
  const double reach = range * omega / pair.closing_speed_m_s;
  return free_flight + (pair.charge_product > 0 ? std::asin(reach) : std::asinh(reach)) / omega;
}

// The normal force of the contact law (thesis eq. 3.1 and 3.4) without damping, > 0 repulsive.
double law_force_n(const Pair& pair, double overlap_m) {
  const auto& c = pair.parameters.coulomb;
  const double ramp = std::clamp(overlap_m + c.range_m, 0.0, c.range_m);
  return pair.parameters.sphere_contact.normal_stiffness_n_m * std::max(overlap_m, 0.0) +
         pair.charge_product * c.stiffness_n_m * ramp;
}

// Two unit spheres of unit density in the x-z plane, 3 m apart centre to centre, the second
// moving along x at `speed_m_s`; the [contact] table with `stiffness` N/m.
std::string two_spheres_2d(const std::string& stiffness, const std::string& speed_m_s) {
  return "[contact]\nnormal_stiffness_n_m = " + stiffness +
         "\n[[sphere]]\nposition_m = [0.0, 0.0]\nradius_m = 1.0\ndensity_kg_m3 = 1.0\n"
         "[[sphere]]\nposition_m = [3.0, 0.0]\nvelocity_m_s = [" + speed_m_s + ", 0.0]\nradius_m = 1.0\n"
         "density_kg_m3 = 1.0\n";
}

} // namespace

TEST_CASE("the uncharged pair meets after gap / speed and stays in contact pi sqrt(m / kn)", "[experiments][record]") {
  const auto scene = experiments::load_dem_scene(appendix_b / "no_charge.toml");
  const Pair pair = pair_of(scene);
  const experiments::DemRecording r = experiments::record_dem_run(scene);
  REQUIRE(r.two_spheres);
  REQUIRE(r.contact_start_s);
  REQUIRE(r.contact_end_s);
  const double kn = pair.parameters.sphere_contact.normal_stiffness_n_m;
  CHECK(*r.contact_start_s == Approx(pair.gap_m / pair.closing_speed_m_s).epsilon(1e-9));
  const double contact_duration_s = std::numbers::pi * std::sqrt(pair.reduced_mass_kg / kn);
  CHECK(*r.contact_end_s - *r.contact_start_s == Approx(contact_duration_s).epsilon(0.005));
  CHECK(r.largest_overlap_m == Approx(pair.closing_speed_m_s * std::sqrt(pair.reduced_mass_kg / kn)).epsilon(0.005));
  // One sample every record_every_steps steps from step 0, and the last step.
  const std::uint64_t every = scene.run.record_every_steps;
  CHECK(r.samples.size() == 1 + (r.steps + every - 1) / every);
  CHECK(r.samples.back().step == r.steps);
  CHECK(r.samples.back().time_s >= scene.run.duration_s);
}

TEST_CASE("charged pairs reach contact when the Coulombian ramp says and feel its force", "[experiments][record]") {
  for (const char* name : {"repulsion_k10", "attraction_k10", "repulsion_range_2", "attraction_range_05"}) {
    INFO(name);
    const auto scene = experiments::load_dem_scene(appendix_b / (std::string(name) + ".toml"));
    const Pair pair = pair_of(scene);
    const experiments::DemRecording r = experiments::record_dem_run(scene);
    REQUIRE(r.contact_start_s);
    CHECK(*r.contact_start_s == Approx(analytic_contact_time_s(pair)).epsilon(1e-6));
    std::size_t in_range = 0, in_contact = 0;
    for (const auto& s : r.samples) {
      in_range += s.overlap_m > -pair.parameters.coulomb.range_m && s.overlap_m < 0.0;
      in_contact += s.overlap_m > 0.0;
      CHECK(s.normal_force_n == Approx(law_force_n(pair, s.overlap_m)).epsilon(1e-9).margin(1e-9));
    }
    CHECK(in_range > 100);
    CHECK(in_contact > 5);
    // Undamped: the energy the pair started with is there at the end, up to the integration error.
    CHECK(r.samples.back().energies.total_j() == Approx(r.samples.front().energies.total_j()).epsilon(1e-3));
  }
}

TEST_CASE("the recording CSV has a header with units and one row per sample", "[experiments][record]") {
  const auto scene = experiments::parse_dem_scene(
      "[run]\ndimension = 2\nsteps = 7\nrecord_every_steps = 3\n" + two_spheres_2d("1.0e3", "-1.0"), "csv.toml");
  const experiments::DemRecording r = experiments::record_dem_run(scene);
  std::istringstream csv(experiments::recording_csv(r));
  std::string line;
  std::getline(csv, line);
  CHECK(line == "time_s,step,kinetic_j,translational_kinetic_j,rotational_kinetic_j,elastic_j,normal_elastic_j,"
                "tangential_elastic_j,rolling_elastic_j,coulomb_j,bond_j,total_j,overlap_m,normal_force_n");
  std::vector<std::string> steps; // the second column
  while (std::getline(csv, line)) {
    const auto first_comma = line.find(',');
    steps.push_back(line.substr(first_comma + 1, line.find(',', first_comma + 1) - first_comma - 1));
  }
  CHECK(steps == std::vector<std::string>{"0", "3", "6", "7"});
}

TEST_CASE("a scene the engine refuses is a scene error naming the file", "[experiments][record]") {
  // kn 1e3 N/m on 0.5 kg: omega = 44.7 rad/s, so a 0.1 s step is far beyond the 0.045 s limit.
  const auto scene = experiments::parse_dem_scene(R"(
[run]
dimension = 3
steps = 10
time_step_s = 0.1
[contact]
normal_stiffness_n_m = 1.0e3
[[sphere]]
position_m = [0.0, 0.0, 0.0]
radius_m = 1.0
density_kg_m3 = 0.238732414637843
[[sphere]]
position_m = [3.0, 0.0, 0.0]
radius_m = 1.0
density_kg_m3 = 0.238732414637843
)",
                                                  "unstable.toml");
  CHECK_THROWS_WITH(experiments::record_dem_run(scene),
                    Catch::StartsWith("unstable.toml: time step 0.1 s is unstable"));
}

TEST_CASE("a run too long to count or to record is refused before any work, naming the file", "[experiments][record]") {
  // 1e300 N/m: a step of ~1e-152 s, so 1 s would be ~1e151 steps (it overflowed to 0 steps and exit 0).
  const auto stiff = experiments::parse_dem_scene("[run]\ndimension = 2\nduration_s = 1.0\n" +
                                                      two_spheres_2d("1.0e300", "0.0"),
                                                  "stiff.toml");
  CHECK_THROWS_WITH(experiments::record_dem_run(stiff),
                    Catch::StartsWith("stiff.toml: run: duration_s 1 s at a time step of") &&
                        Catch::Contains("more than the 1e+12 steps"));
  // 1e11 steps recorded every step: ~1e13 bytes of samples, more than any machine this runs on.
  const auto recorded = experiments::parse_dem_scene("[run]\ndimension = 2\nsteps = 100000000000\n" + two_spheres_2d("1.0e3", "0.0"),
                                                     "recorded.toml");
  CHECK_THROWS_WITH(experiments::record_dem_run(recorded),
                    Catch::StartsWith("recorded.toml: run: 100000000000 steps recorded every 1") &&
                        Catch::Contains("raise record_every_steps"));
}
