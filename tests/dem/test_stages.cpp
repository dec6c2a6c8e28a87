#include <catch2/catch.hpp>

#include "benderlab/dem/measurements.hpp"
#include "benderlab/dem/specimen.hpp"
#include "benderlab/dem/stages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

using namespace benderlab::dem;

namespace {

constexpr double diameter_m = 1e-6; // slab thickness of the stresses: one sphere diameter

// A reduced specimen: short rods (7 spheres) so each test runs in well under a second; water at
// pH 4 (kCoul 0.5 N/m, edges positive).
System<2> reduced_gas(double coulomb_n_m = 0.5, RodCharges charges = RodCharges::ends_positive,
                      double height_to_width = 1.0, int rod_count = 12) {
  GasSettings g;
  g.height_to_width = height_to_width;
  g.rod_count = rod_count;
  g.spheres_per_rod = 7;
  g.charges = charges;
  g.seed = 21;
  return System<2>(generate_gas(thesis_table_3_1(coulomb_n_m, 0.0), g), {});
}

IsotropicCompressionSettings quick_compression() {
  IsotropicCompressionSettings s;
  s.wall_speed_m_s = 10.0;
  s.max_steps = 200'000;
  // Without drag these 12 short rods pack to e 0.66 (the reduced scene's note); the later
  // stages need a looser specimen to load.
  s.background_damping_kg_s = 3.16e-10;
  return s;
}

double top_stress(const System<2>& s) {
  return wall_normal_stress(s, index_of(BoxWall::top), box_width_m(s), diameter_m);
}

// Loading waits until the load has reached the bottom wall too.
double lower_wall_stress(const System<2>& s) {
  return std::min(top_stress(s), wall_normal_stress(s, index_of(BoxWall::bottom), box_width_m(s), diameter_m));
}

// Records what a stage reports as done.
struct ProgressLog {
  std::vector<double> fractions;
  StageProgress callback() {
    return [this](double f) { fractions.push_back(f); };
  }
  bool monotone_in_unit_interval() const {
    for (std::size_t k = 0; k < fractions.size(); ++k) {
      if (fractions[k] < 0.0 || fractions[k] > 1.0) return false;
      if (k > 0 && fractions[k] < fractions[k - 1]) return false;
    }
    return true;
  }
};

// A specimen just past the fluid-solid transition, walls at rest.
System<2> compressed_specimen() {
  System<2> system = reduced_gas();
  compress_isotropically(system, quick_compression());
  return system;
}

} // namespace

TEST_CASE("isotropic compression stops at the fluid-solid transition", "[dem][stages]") {
  System<2> system = reduced_gas();
  const double side = box_width_m(system);
  ProgressLog log;
  const IsotropicCompressionSettings settings = quick_compression();
  const StageReport r = compress_isotropically(system, settings, log.callback());
  CHECK(r.stop == StageStop::fluid_solid_transition);
  CHECK(r.steps % settings.check_interval_steps == 0);

  // The moving walls carried load when it stopped (the force on the wall, read directly).
  const double top_force = -system.walls()[index_of(BoxWall::top)].force_n.dot(Vec<2>(0.0, -1.0));
  const double right_force = -system.walls()[index_of(BoxWall::right)].force_n.dot(Vec<2>(-1.0, 0.0));
  CHECK(top_force > 0.0);
  CHECK(right_force > 0.0);
  CHECK(r.vertical_stress_pa == Approx(top_force / (box_width_m(system) * diameter_m)).epsilon(1e-12));
  const Coordination c = coordination(system);
  CHECK(c.mechanical_per_rod + c.long_range_per_rod >= settings.interactions_per_rod);

  // Both walls travelled speed x time; the others stayed; all are at rest now.
  const double travel = settings.wall_speed_m_s * static_cast<double>(r.steps) * system.time_step_s();
  CHECK(box_width_m(system) == Approx(side - travel).epsilon(1e-9));
  CHECK(box_height_m(system) == Approx(side - travel).epsilon(1e-9));
  CHECK(system.walls()[index_of(BoxWall::left)].offset_m == 0.0);
  CHECK(system.walls()[index_of(BoxWall::bottom)].offset_m == 0.0);
  for (const Wall<2>& wall : system.walls()) CHECK(wall.motion.velocity_m_s == 0.0);

  CHECK(r.void_ratio == Approx(void_ratio(system.particles(), box_area_m2(system))).epsilon(1e-12));
  CHECK(r.void_ratio < 20.0);
  CHECK(system.parameters().background_damping_kg_s == settings.background_damping_kg_s);
  CHECK(!log.fractions.empty());
  CHECK(log.monotone_in_unit_interval());
}

TEST_CASE("isotropic compression of a tall box keeps its shape", "[dem][stages]") {
  // 24 rods, twice as tall as wide: the box is about 7 rod lengths wide.
  System<2> system = reduced_gas(0.5, RodCharges::ends_positive, 2.0, 24);
  const double width = box_width_m(system);
  const double height = box_height_m(system);
  REQUIRE(height == Approx(2.0 * width).epsilon(1e-15));
  IsotropicCompressionSettings settings = quick_compression();
  settings.height_to_width = 2.0;
  const StageReport r = compress_isotropically(system, settings);
  CHECK(r.stop == StageStop::fluid_solid_transition);
  // The top wall travelled speed x time, the right one half of it: equal strain rates.
  const double travel = settings.wall_speed_m_s * static_cast<double>(r.steps) * system.time_step_s();
  CHECK(travel > 0.2 * height);
  CHECK(box_height_m(system) == Approx(height - travel).epsilon(1e-9));
  CHECK(box_width_m(system) == Approx(width - travel / 2.0).epsilon(1e-9));
  CHECK(box_height_m(system) == Approx(2.0 * box_width_m(system)).epsilon(1e-9));
  CHECK(r.void_ratio < 20.0);
  settings.height_to_width = -1.0;
  CHECK_THROWS_WITH(compress_isotropically(system, settings), Catch::Contains("height to width ratio = -1"));
}

TEST_CASE("isotropic compression stops when the walls crush rods that never reach the transition",
          "[dem][stages]") {
  // 12 short rods in a box 3 times taller than wide stack up in a column: 2.5 partners each,
  // never the 3 of the criterion, so the walls close in until the box is smaller than the rods.
  System<2> system = reduced_gas(0.5, RodCharges::ends_positive, 3.0);
  IsotropicCompressionSettings settings = quick_compression();
  settings.height_to_width = 3.0;
  CHECK_THROWS_WITH(compress_isotropically(system, settings),
                    Catch::Contains("is smaller than the rods' area") && Catch::Contains("transition was not reached"));
  for (const Wall<2>& wall : system.walls()) CHECK(wall.motion.velocity_m_s == 0.0);
}

TEST_CASE("isotropic compression gives rods the affine velocity of their centre", "[dem][stages]") {
  // With the cap at one step, the velocities after that step are the affine field plus one step
  // of forces (none: the gas does not interact and touches no wall).
  System<2> system = reduced_gas();
  const double side = box_width_m(system);
  IsotropicCompressionSettings settings = quick_compression();
  settings.max_steps = 1;
  settings.check_interval_steps = 1;
  settings.background_damping_kg_s = 0.0; // drag would slow the rods by 1e-5 of their speed
  const std::vector<Vec<2>> before = system.particles().position;
  CHECK_THROWS_AS(compress_isotropically(system, settings), StageError);
  // At the cap the affine field is taken away again, so each rod moved one step of the field
  // at its centre and now rests.
  const Particles<2>& p = system.particles();
  const double dt = system.time_step_s();
  for (std::size_t i = 0; i < p.size(); i += 7) {
    Vec<2> centre = Vec<2>::Zero();
    for (std::size_t k = i; k < i + 7; ++k) centre += before[k] / 7.0;
    const Vec<2> expected = -settings.wall_speed_m_s / side * centre * dt;
    for (std::size_t k = i; k < i + 7; ++k) {
      CHECK((p.position[k] - before[k] - expected).norm() < 1e-9 * expected.norm());
      CHECK(p.velocity[k].norm() < 1e-9 * settings.wall_speed_m_s);
    }
  }
}

TEST_CASE("relaxation brings kinetic energy below 1e-5 of the spring energy", "[dem][stages]") {
  System<2> system = compressed_specimen();
  const double width = box_width_m(system);
  const double height = box_height_m(system);
  RelaxationSettings settings;
  settings.max_steps = 400'000;
  ProgressLog log;
  const StageReport r = relax(system, settings, log.callback());
  CHECK(r.stop == StageStop::relaxed);
  const Energies e = system.energies();
  const double springs = e.normal_elastic_j + e.tangential_elastic_j + e.rolling_elastic_j + e.bond_j;
  CHECK(springs > 0.0);
  CHECK(e.kinetic_j() < 1e-5 * springs);
  CHECK(box_width_m(system) == width);
  CHECK(box_height_m(system) == height);
  CHECK(log.monotone_in_unit_interval());
}

TEST_CASE("relaxation of a face-to-face packing counts its Coulombian potential", "[dem][stages]") {
  // All spheres negative (alkaline): the rods repel and barely touch, so the springs hold little
  // of the stored energy. Whichever way the stage ends, its criterion must hold at the end.
  System<2> system = reduced_gas(0.5, RodCharges::all_negative);
  compress_isotropically(system, quick_compression());
  REQUIRE(system.energies().coulomb_j > 0.0);
  RelaxationSettings settings;
  settings.repulsive_packing = true;
  settings.max_steps = 400'000;
  const StageReport r = relax(system, settings);
  CHECK_THAT(r.why, Catch::Contains("kinetic / (spring + Coulombian) energy"));
  const Energies e = system.energies();
  const double springs = e.normal_elastic_j + e.tangential_elastic_j + e.rolling_elastic_j + e.bond_j;
  if (r.stop == StageStop::relaxed) {
    CHECK(e.kinetic_j() < 1e-5 * (springs + e.coulomb_j));
  } else {
    REQUIRE(r.stop == StageStop::unloaded);
    const double pair_at_contact_j = 0.5 * system.parameters().coulomb.stiffness_n_m *
                                     std::pow(system.parameters().coulomb.range_m, 2);
    CHECK(springs + e.coulomb_j < 1e-5 * pair_at_contact_j);
    CHECK(e.kinetic_j() < 1e-5 * pair_at_contact_j);
  }
}

TEST_CASE("relaxation ends when a repulsive packing lets go of its load and comes to rest", "[dem][stages]") {
  // Two all-negative 7-sphere rods side by side, 0.25 um apart (the range is 0.5 um), at rest: the
  // repulsion pushes them out of range, after which nothing is loaded and the ratio of kinetic to
  // stored energy is a ratio of round-off.
  const System<2> gas = reduced_gas(0.5, RodCharges::all_negative, 1.0, 2);
  SceneState<2> state = gas.state();
  state.forces_current = false; // the spheres move below
  Particles<2>& p = state.particles;
  REQUIRE(p.size() == 14u);
  const double range = state.parameters.coulomb.range_m;
  const double top = -state.walls[index_of(BoxWall::top)].offset_m;
  for (std::size_t k = 0; k < 7; ++k) {
    p.velocity[k].setZero();
    p.velocity[k + 7].setZero();
    p.position[k + 7] = p.position[k] + Vec<2>(0.0, 2.0 * p.radius[k] + 0.5 * range);
    REQUIRE(p.position[k + 7].y() + p.radius[k] + range < top);
  }
  System<2> system(state, {});
  REQUIRE(system.energies().coulomb_j > 0.0);
  RelaxationSettings settings;
  settings.repulsive_packing = true;
  settings.max_steps = 4'000'000;
  const StageReport r = relax(system, settings);
  CHECK(r.stop == StageStop::unloaded);
  CHECK_THAT(r.why, Catch::Contains("unloaded: stored energy"));
  const double pair_at_contact_j = 0.5 * state.parameters.coulomb.stiffness_n_m * range * range;
  const Energies e = system.energies();
  CHECK(e.kinetic_j() < 1e-5 * pair_at_contact_j);
  CHECK(e.coulomb_j + e.normal_elastic_j + e.bond_j < 1e-5 * pair_at_contact_j);
  const Particles<2>& end = system.particles();
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < 7; ++a) {
    for (std::size_t b = 7; b < 14; ++b) closest = std::min(closest, (end.position[a] - end.position[b]).norm());
  }
  // At the edge of the range: a pair storing below 1e-5 x kCoul delta*^2 / 2 is within range by
  // less than sqrt(1e-5) delta*.
  CHECK(closest > 2.0 * end.radius[0] + range * (1.0 - std::sqrt(1e-5)));
}

TEST_CASE("relaxation refuses the repulsive-packing criterion where pairs can attract", "[dem][stages]") {
  RelaxationSettings settings;
  settings.repulsive_packing = true;
  System<2> uncharged = reduced_gas(0.0); // kCoul 0: no Coulombian term at all
  CHECK_THROWS_WITH(relax(uncharged, settings), Catch::Contains("repulsive_packing needs the Coulombian term on"));
  System<2> edge_to_face = reduced_gas(0.5, RodCharges::ends_positive);
  CHECK_THROWS_WITH(relax(edge_to_face, settings), Catch::Contains("charges of one sign"));
}

TEST_CASE("a stage that reaches its step cap says so", "[dem][stages]") {
  System<2> system = compressed_specimen();
  RelaxationSettings settings;
  settings.max_steps = 400;
  try {
    relax(system, settings);
    FAIL("relaxation finished in 400 steps");
  } catch (const StageError& error) {
    CHECK_THAT(error.what(), Catch::Contains("relaxation: stopped at the cap of 400 steps"));
    CHECK(error.report().stop == StageStop::step_cap);
    CHECK(error.report().steps == 400u);
  }
}

TEST_CASE("1-D loading stops at the first step past the target and unloading rebounds", "[dem][stages]") {
  System<2> system = compressed_specimen();
  system.run(2000); // let the impact of the stopped walls fade
  OneDimensionalSettings load;
  load.wall_step_m = 2e-11;
  load.target_stress_pa = lower_wall_stress(system) + 50e3;

  // The same loading by hand, on a copy: the stage must stop where the stress first crosses.
  System<2> by_hand = system;
  by_hand.wall(index_of(BoxWall::top)).motion.velocity_m_s = load.wall_step_m / by_hand.time_step_s();
  by_hand.set_background_damping(load.background_damping_kg_s);
  std::uint64_t crossing = 0;
  double before_crossing = lower_wall_stress(by_hand);
  while (lower_wall_stress(by_hand) < load.target_stress_pa && crossing < 200'000) {
    before_crossing = lower_wall_stress(by_hand);
    by_hand.step();
    ++crossing;
  }

  const double e_start = void_ratio(system.particles(), box_area_m2(system));
  const double height_start = box_height_m(system);
  const StageReport loaded = load_to_stress(system, load);
  REQUIRE(loaded.stop == StageStop::target_stress_reached);
  CHECK(loaded.steps == crossing);
  const double reached = std::min(loaded.vertical_stress_pa, loaded.bottom_stress_pa);
  CHECK(reached >= load.target_stress_pa);
  CHECK(reached - load.target_stress_pa <= reached - before_crossing);
  CHECK(loaded.void_ratio < e_start);
  CHECK(box_height_m(system) == Approx(height_start - static_cast<double>(loaded.steps) * load.wall_step_m).epsilon(1e-9));

  OneDimensionalSettings unload = load;
  unload.target_stress_pa = 0.2 * reached;
  const StageReport unloaded = unload_to_stress(system, unload);
  REQUIRE(unloaded.stop == StageStop::target_stress_reached);
  CHECK(unloaded.vertical_stress_pa <= unload.target_stress_pa);
  CHECK(unloaded.bottom_stress_pa <= unload.target_stress_pa);
  CHECK(unloaded.void_ratio > loaded.void_ratio);

  OneDimensionalSettings reload = load;
  reload.target_stress_pa = 3.0 * reached;
  const StageReport reloaded = load_to_stress(system, reload);
  CHECK(reloaded.stop == StageStop::target_stress_reached);
  CHECK(std::min(reloaded.vertical_stress_pa, reloaded.bottom_stress_pa) >= reload.target_stress_pa);
  CHECK(reloaded.void_ratio < unloaded.void_ratio);
}

TEST_CASE("1-D stages refuse targets on the wrong side of the current stress", "[dem][stages]") {
  System<2> system = reduced_gas(); // at rest: zero vertical stress
  OneDimensionalSettings s;
  s.target_stress_pa = 0.0;
  CHECK_THROWS_WITH(load_to_stress(system, s), Catch::Contains("1-D loading: target vertical stress 0 Pa must be above"));
  CHECK_THROWS_WITH(unload_to_stress(system, s), Catch::Contains("must be below the current 0 Pa"));
  s.target_stress_pa = -5.0;
  CHECK_THROWS_WITH(unload_to_stress(system, s), Catch::Contains("target stress = -5 Pa must be finite and >= 0"));
  s.target_stress_pa = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(load_to_stress(system, s), Catch::Contains("target stress = nan Pa"));
  s.target_stress_pa = 1e3;
  s.wall_step_m = 0.0;
  CHECK_THROWS_WITH(load_to_stress(system, s), Catch::Contains("wall step = 0 m per time step must be finite and > 0"));
  IsotropicCompressionSettings iso;
  iso.wall_speed_m_s = -1.0;
  CHECK_THROWS_WITH(compress_isotropically(system, iso), Catch::Contains("wall speed = -1 m/s"));
  RelaxationSettings relaxation;
  relaxation.max_steps = 0;
  CHECK_THROWS_WITH(relax(system, relaxation), Catch::Contains("relaxation: max steps must be at least 1"));
  // The step count is what was asked: nothing ran.
  CHECK(system.step_count() == 0u);
}

TEST_CASE("stages need the four walls of the specimen box", "[dem][stages]") {
  GasSettings few;
  few.rod_count = 3;
  SceneState<2> scene = generate_gas(thesis_table_3_1(0.5, 0.0), few);
  scene.walls.pop_back();
  System<2> system(scene, {});
  CHECK_THROWS_WITH(relax(system, RelaxationSettings{}), Catch::Contains("four walls bottom, top, left, right"));
}

TEST_CASE("unloading stops when the top wall is free and the side walls hold the bottom load", "[dem][stages]") {
  // One rod of 7 spheres across the box, its end spheres pressed 50 nm into the side walls and its
  // spheres 2 nm into the bottom wall; the top wall touches nothing. The side walls' tangential
  // springs hold the rod down (the push 7 kn 2 nm = 1.4e-5 N is below the friction limit
  // 2 mu kn 50 nm = 3e-5 N), so it settles with the bottom wall loaded however far the top wall
  // moves away.
  const InteractionParameters material = thesis_table_3_1(0.0, 0.0);
  const double radius = 0.5e-6;
  SceneState<2> scene;
  scene.parameters = material;
  RodSpec<2> rod;
  rod.sphere_count = 7;
  rod.centre_m = Vec<2>(2.0e-6 - 0.05e-6, radius - 2e-9); // rod 8 R = 4 um long, ends 50 nm in the walls
  add_rod(rod, scene.particles, scene.bonds);
  const double side = 2.0 * rod.centre_m.x();
  scene.walls = specimen_box_walls(side, side);
  scene.box.upper_m = Vec<2>(side, side);
  System<2> system(scene, {});
  system.set_background_damping(3e-7); // settles on the springs within ~1000 steps
  system.run(20'000);
  const double bottom_before = wall_normal_stress(system, index_of(BoxWall::bottom), box_width_m(system), diameter_m);
  REQUIRE(bottom_before > 1e3);
  REQUIRE(top_stress(system) == 0.0);

  OneDimensionalSettings unload;
  unload.target_stress_pa = 0.1 * bottom_before;
  unload.free_wall_steps = 2000;
  unload.max_steps = 100'000;
  const StageReport r = unload_to_stress(system, unload);
  CHECK(r.stop == StageStop::top_wall_free);
  CHECK(r.steps == unload.free_wall_steps); // free from the first step
  CHECK(r.bottom_stress_pa > unload.target_stress_pa);
  CHECK_THAT(r.why, Catch::Contains("top wall has touched nothing for 2000 steps") &&
                        Catch::Contains("bottom wall still carries"));
  CHECK(system.walls()[index_of(BoxWall::top)].motion.velocity_m_s == 0.0);

  // Loading is not cut short by a free top wall: it moves down until the load arrives.
  OneDimensionalSettings load;
  load.target_stress_pa = 0.5 * bottom_before;
  load.free_wall_steps = 2000;
  load.wall_step_m = 1e-9;
  load.max_steps = 100'000;
  CHECK(load_to_stress(system, load).stop == StageStop::target_stress_reached);
}
