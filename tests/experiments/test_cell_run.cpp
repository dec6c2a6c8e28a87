// Periodic cell scenes (cell_scene.hpp) and runs (cell_run.hpp): what a file says reaches the
// stages, a bad key is reported at its line, and a reduced run goes gas -> isotropic -> relaxation
// -> 1-D compression with the geometry and mechanics a 1-D compression must have.
#include <catch2/catch.hpp>

#include "benderlab/experiments/cell_run.hpp"

#include <cmath>
#include <filesystem>
#include <string>

using namespace benderlab;
using experiments::CellScene;

namespace {

// Every key; line numbers matter to the error tests below.
const std::string full_scene = R"(title = "every key"
[contact]
normal_stiffness_n_m = 2.0e6
friction_coefficient = 0.5
[coulomb]
stiffness_n_m = 50.0
range_m = 0.5
[cell]
spheres = 30
radius_m = 2.0
smallest_radius_m = 0.5
fuller_exponent = 0.45
density_kg_m3 = 3.0
charge = 1
void_ratio = 8.0
gap_m = 0.1
seed = 9
[isotropic]
strain_rate_1_s = 0.2
spring_energy_target_j = 100.0
background_damping_kg_s = 1.5
max_steps = 1000
[relaxation]
background_damping_kg_s = 2.0
kinetic_to_elastic = 1e-4
max_steps = 2000
[oedometer]
strain_rate_1_s = 0.03
vertical_strain = 0.2
background_damping_kg_s = 0.5
[run]
threads = 2
record_every_steps = 300
time_step_fraction = 0.01
)";

CellScene parse(const std::string& text) { return experiments::parse_cell_scene(text, "cell.toml"); }

std::string edited(const std::string& from, const std::string& to) {
  std::string text = full_scene;
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

const std::filesystem::path reduced = std::filesystem::path(BENDERLAB_TEST_DATA_DIR).parent_path().parent_path() /
                                      "experiments" / "periodic_cell" / "reduced_repulsive.toml";

} // namespace

TEST_CASE("a cell scene gives the settings it names", "[experiments][cell]") {
  const CellScene s = parse(full_scene);
  CHECK(s.title == "every key");
  CHECK(s.parameters.sphere_contact.normal_stiffness_n_m == 2.0e6);
  CHECK(s.parameters.sphere_contact.friction_coefficient == 0.5);
  CHECK(s.parameters.coulomb.stiffness_n_m == 50.0);
  CHECK(s.parameters.coulomb.range_m == 0.5);
  CHECK(s.cell.sphere_count == 30);
  CHECK(s.cell.radius_m == 2.0);
  CHECK(s.cell.smallest_radius_m == 0.5);
  CHECK(s.cell.fuller_exponent == 0.45);
  CHECK(s.cell.density_kg_m3 == 3.0);
  CHECK(s.cell.charge == 1);
  CHECK(s.cell.void_ratio == 8.0);
  CHECK(s.cell.gap_m == 0.1);
  CHECK(s.cell.seed == 9);
  CHECK(s.isotropic.strain_rate_1_s == 0.2);
  CHECK(s.isotropic.spring_energy_target_j == 100.0);
  CHECK(s.isotropic.background_damping_kg_s == 1.5);
  CHECK(s.isotropic.max_steps == 1000);
  CHECK(s.relaxation.background_damping_kg_s == 2.0);
  CHECK(s.relaxation.kinetic_to_elastic == 1e-4);
  CHECK(s.relaxation.max_steps == 2000);
  CHECK(s.oedometer.strain_rate_1_s == 0.03);
  CHECK(s.oedometer.vertical_strain == 0.2);
  CHECK(s.oedometer.background_damping_kg_s == 0.5);
  CHECK(s.system.threads == 2);
  CHECK(s.system.time_step_fraction == 0.01);
  CHECK(s.record_every_steps == 300);
}

TEST_CASE("a cell scene leaves what it does not name at the thesis' values", "[experiments][cell]") {
  const CellScene s = parse("[contact]\nnormal_stiffness_n_m = 1.0e6\n");
  CHECK(s.title == "cell");
  CHECK(s.cell.sphere_count == 400);                     // thesis 8.2
  CHECK(s.cell.charge == -1);                            // "all negatively charged"
  CHECK(s.cell.smallest_radius_m == 0.0);                // monodisperse
  CHECK(s.isotropic.spring_energy_target_j == 16000.0);  // 8.2.2
  CHECK(s.isotropic.strain_rate_1_s == 0.01);
  CHECK(s.relaxation.kinetic_to_elastic == 1e-5);
  CHECK(s.parameters.coulomb.stiffness_n_m == 0.0);
}

TEST_CASE("a bad cell scene names its file, line and value", "[experiments][cell]") {
  CHECK_THROWS_WITH(parse(edited("charge = 1", "charge = 2")),
                    Catch::StartsWith("cell.toml:14:") && Catch::Contains("must be -1, 0 or 1, found 2"));
  CHECK_THROWS_WITH(parse(edited("smallest_radius_m = 0.5", "smallest_radius_m = 2.5")),
                    Catch::StartsWith("cell.toml:11:") && Catch::Contains("must be below radius_m = 2 m"));
  CHECK_THROWS_WITH(parse(edited("vertical_strain = 0.2", "vertical_strain = 1.0")),
                    Catch::StartsWith("cell.toml:29:") && Catch::Contains("must be below 1"));
  CHECK_THROWS_WITH(parse(edited("spheres = 30", "sphere = 30")),
                    Catch::StartsWith("cell.toml:9:1: cell.sphere: unknown key"));
  CHECK_THROWS_WITH(parse(edited("title = \"every key\"", "bond_rest_overlap_m = 0.5")),
                    Catch::Contains("has no bonds"));
}

TEST_CASE("a reduced cell run: stages in order, exact 1-D geometry, K0 below 1", "[experiments][cell]") {
  const CellScene scene = experiments::load_cell_scene(reduced);
  std::vector<std::string> milestones;
  const experiments::CellResult r =
      experiments::run_cell(scene, {}, [&](const std::string& name, const dem::System<3>&) { milestones.push_back(name); });
  CHECK(milestones == std::vector<std::string>{"prepared", "compressed"});
  REQUIRE(r.records.size() > 4);
  CHECK(r.records.front().stage == "gas");
  CHECK(r.records.front().state.void_ratio == Approx(3.0).epsilon(1e-12));
  CHECK(r.records.back().stage == "oedometer");
  for (std::size_t k = 1; k < r.records.size(); ++k) CHECK(r.records[k].step > r.records[k - 1].step);
  CHECK(r.isotropic.state.spring_energy_j >= scene.isotropic.spring_energy_target_j);
  CHECK(r.relaxation.why.find("translational kinetic") != std::string::npos);
  // The cell shrinks in z only: (1 + e) scales with the height.
  const double rate_dt = scene.oedometer.strain_rate_1_s * r.time_step_s;
  const double height_ratio = std::exp(-rate_dt * static_cast<double>(r.oedometer.steps));
  CHECK(1.0 - height_ratio >= scene.oedometer.vertical_strain);
  CHECK(r.oedometer.state.void_ratio == Approx((1.0 + r.relaxation.state.void_ratio) * height_ratio - 1.0).epsilon(1e-9));
  // 1-D compression loads the vertical more than the held sides, and repulsion acts across gaps.
  const Eigen::Matrix3d& sigma = r.oedometer.state.stress_pa;
  CHECK(sigma(2, 2) > sigma(0, 0));
  CHECK(sigma(2, 2) > sigma(1, 1));
  CHECK(sigma(2, 2) > r.relaxation.state.stress_pa(2, 2));
  CHECK(r.relaxation.state.long_range_per_sphere > 0.0);
}
