#include <catch2/catch.hpp>

#include "benderlab/dem/rods.hpp"
#include "benderlab/dem/snapshot.hpp"
#include "scratch_folder.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

using namespace benderlab::dem;
namespace fs = std::filesystem;

namespace {

constexpr double radius_m = 0.5e-6;
constexpr double touch_overlap_m = 0.02e-6; // every initial contact, loads each by kn * 20 nm = 2e-5 N
constexpr double rod_length_m = 6.0 * radius_m; // 5 spheres overlapping by R: end surface to end surface

std::size_t entries(const ScratchFolder& folder) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(folder.path()), {}));
}

template <int D> Wall<D> plane(const std::string& name, const Vec<D>& normal, double offset_m) {
  Wall<D> wall;
  wall.name = name;
  wall.normal = normal;
  wall.offset_m = offset_m;
  return wall;
}

template <int D> RodSpec<D> rod(const Vec<D>& centre_m, const Vec<D>& axis, const Vec<D>& velocity_m_s) {
  RodSpec<D> spec;
  spec.centre_m = centre_m;
  spec.axis = axis;
  spec.sphere_count = 5;
  spec.radius_m = radius_m;
  spec.overlap_m = radius_m;
  spec.velocity_m_s = velocity_m_s;
  spec.charges = RodCharges::ends_positive;
  return spec;
}

// Two rows of two rods end to end, squeezed between four walls (20 nm overlap at each contact; the
// upper row is shifted 0.1 um along x, so each of its spheres sits obliquely on one sphere below and
// it overlaps the right wall by 120 nm); the lid follows a table that presses 40 nm further. Two
// rods start sliding in opposite directions, so every part of the contact law (normal, tangential,
// rolling, Coulomb ramp, bonds) carries load.
SceneState<2> squeezed_rows_2d() {
  SceneState<2> s;
  s.parameters = thesis_table_3_1(0.5, 3.16e-9);
  const double lower_row_z = radius_m - touch_overlap_m;
  const double dz = std::sqrt(std::pow(2.0 * radius_m - touch_overlap_m, 2) - std::pow(0.1e-6, 2));
  const double upper_row_z = lower_row_z + dz;
  const double first_x = 0.5 * rod_length_m - touch_overlap_m;
  const double second_x = first_x + rod_length_m - touch_overlap_m;
  const double right_wall_x = second_x + 0.5 * rod_length_m - touch_overlap_m;
  const double lid_z = upper_row_z + radius_m - touch_overlap_m;
  const Vec<2> x_axis = Vec<2>::UnitX();
  add_rod(rod<2>({first_x, lower_row_z}, x_axis, {0.0, 0.0}), s.particles, s.bonds);
  add_rod(rod<2>({second_x, lower_row_z}, x_axis, {-0.5, 0.0}), s.particles, s.bonds);
  add_rod(rod<2>({first_x + 0.1e-6, upper_row_z}, x_axis, {0.5, 0.0}), s.particles, s.bonds);
  add_rod(rod<2>({second_x + 0.1e-6, upper_row_z}, x_axis, {0.0, 0.0}), s.particles, s.bonds);
  s.box.upper_m = {right_wall_x, lid_z};
  s.walls.push_back(plane<2>("floor", {0.0, 1.0}, 0.0));
  s.walls.push_back(plane<2>("left", {1.0, 0.0}, 0.0));
  s.walls.push_back(plane<2>("right", {-1.0, 0.0}, -right_wall_x));
  Wall<2> lid = plane<2>("lid", {0.0, -1.0}, -lid_z);
  lid.motion.times_s = {0.0, 1e-8, 2e-8};
  lid.motion.offsets_m = {-lid_z, -lid_z + 0.03e-6, -lid_z + 0.04e-6};
  s.walls.push_back(lid);
  return s;
}

// Twelve rows of six rods between four walls, each row touching the next obliquely (every other
// row shifted 0.1 um along x), neighbouring rods sliding in opposite directions: about 1,000 listed
// pairs, touching and Coulomb-only ones mixed, so the pair loop works through several batches.
SceneState<2> stacked_rows_2d(double speed_m_s) {
  SceneState<2> s;
  s.parameters = thesis_table_3_1(0.5, 3.16e-9);
  constexpr int rows = 12;
  constexpr int rods_per_row = 6;
  const double lower_row_z = radius_m - touch_overlap_m;
  const double dz = std::sqrt(std::pow(2.0 * radius_m - touch_overlap_m, 2) - std::pow(0.1e-6, 2));
  const double first_x = 0.5 * rod_length_m - touch_overlap_m;
  const double rod_pitch = rod_length_m - touch_overlap_m;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < rods_per_row; ++c) {
      const Vec<2> centre{first_x + c * rod_pitch + 0.1e-6 * (r % 2), lower_row_z + r * dz};
      add_rod(rod<2>(centre, Vec<2>::UnitX(), {(r + c) % 2 == 0 ? speed_m_s : -speed_m_s, 0.0}), s.particles, s.bonds);
    }
  }
  const double right_wall_x = first_x + (rods_per_row - 0.5) * rod_pitch;
  const double lid_z = lower_row_z + (rows - 1) * dz + radius_m - touch_overlap_m;
  s.box.upper_m = {right_wall_x, lid_z};
  s.walls.push_back(plane<2>("floor", {0.0, 1.0}, 0.0));
  s.walls.push_back(plane<2>("left", {1.0, 0.0}, 0.0));
  s.walls.push_back(plane<2>("right", {-1.0, 0.0}, -right_wall_x));
  s.walls.push_back(plane<2>("lid", {0.0, -1.0}, -lid_z));
  return s;
}

// 3-D: two rods along x on the floor and two along y lying across them, in a box periodic in x and
// y (the first rod crosses the x boundary) and pressed by a lid moving down at 1 m/s.
SceneState<3> crossed_rods_periodic_3d() {
  SceneState<3> s;
  s.parameters = thesis_table_3_1(0.5, 3.16e-9);
  const double side_m = 6e-6;
  const double lower_z = radius_m - touch_overlap_m;
  const double upper_z = lower_z + std::sqrt(std::pow(2.0 * radius_m - touch_overlap_m, 2) - std::pow(0.1e-6, 2));
  const double lid_z = upper_z + radius_m - touch_overlap_m;
  s.box.upper_m = {side_m, side_m, lid_z};
  s.box.periodic = {true, true, false};
  add_rod(rod<3>({0.2e-6, 1.5e-6, lower_z}, Vec<3>::UnitX(), {0.0, 0.3, 0.0}), s.particles, s.bonds);
  add_rod(rod<3>({3.2e-6, 4.5e-6, lower_z}, Vec<3>::UnitX(), {-0.4, 0.0, 0.0}), s.particles, s.bonds);
  add_rod(rod<3>({0.8e-6, 1.5e-6, upper_z}, Vec<3>::UnitY(), {0.4, 0.0, 0.0}), s.particles, s.bonds);
  add_rod(rod<3>({3.8e-6, 4.5e-6, upper_z}, Vec<3>::UnitY(), {0.0, -0.3, 0.0}), s.particles, s.bonds);
  s.walls.push_back(plane<3>("floor", {0.0, 0.0, 1.0}, 0.0));
  Wall<3> lid = plane<3>("lid", {0.0, 0.0, -1.0}, -lid_z);
  lid.motion.velocity_m_s = 1.0;
  s.walls.push_back(lid);
  return s;
}

template <int D> SceneState<D> dense_scene() {
  if constexpr (D == 2) {
    return squeezed_rows_2d();
  } else {
    return crossed_rods_periodic_3d();
  }
}

// A small skin makes the neighbour list rebuild every few steps, so a resumed run rebuilds at other
// steps than the uninterrupted one, as any real restart does.
SystemSettings settings_with_threads(int threads) {
  SystemSettings settings;
  settings.skin_m = 0.01e-6;
  settings.threads = threads;
  return settings;
}

// Bitwise equality: "same number" is not enough for a restart, -0.0 and 0.0 must also agree.
bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
template <typename Integer> requires std::is_integral_v<Integer> bool same(Integer a, Integer b) { return a == b; }
template <int R> bool same(const Vec<R>& a, const Vec<R>& b) {
  for (int k = 0; k < R; ++k) {
    if (!same(a[k], b[k])) return false;
  }
  return true;
}
template <std::size_t R> bool same(const std::array<bool, R>& a, const std::array<bool, R>& b) { return a == b; }
bool same(const Bond& a, const Bond& b) { return a.first == b.first && a.second == b.second; }
template <int D> bool same(const PairHistory<D>& a, const PairHistory<D>& b) {
  return a.first == b.first && a.second == b.second && same(a.tangential_spring_m, b.tangential_spring_m) &&
         same(a.rolling_spring_m, b.rolling_spring_m);
}
template <int D> bool same(const WallHistory<D>& a, const WallHistory<D>& b) {
  return a.wall == b.wall && a.sphere == b.sphere && same(a.tangential_spring_m, b.tangential_spring_m) &&
         same(a.rolling_spring_m, b.rolling_spring_m);
}
bool same(const ContactParameters& a, const ContactParameters& b) {
  return same(a.normal_stiffness_n_m, b.normal_stiffness_n_m) && same(a.normal_damping_kg_s, b.normal_damping_kg_s) &&
         same(a.tangential_stiffness_n_m, b.tangential_stiffness_n_m) &&
         same(a.tangential_damping_kg_s, b.tangential_damping_kg_s) &&
         same(a.friction_coefficient, b.friction_coefficient) &&
         same(a.rolling_stiffness_n_m, b.rolling_stiffness_n_m) &&
         same(a.rolling_damping_kg_s, b.rolling_damping_kg_s) &&
         same(a.rolling_friction_coefficient, b.rolling_friction_coefficient);
}
template <typename T> bool same(const std::vector<T>& a, const std::vector<T>& b);
template <int D> bool same(const Wall<D>& a, const Wall<D>& b) {
  return a.name == b.name && same(a.normal, b.normal) && same(a.offset_m, b.offset_m) &&
         same(a.motion.velocity_m_s, b.motion.velocity_m_s) && same(a.motion.times_s, b.motion.times_s) &&
         same(a.motion.offsets_m, b.motion.offsets_m) && same(a.force_n, b.force_n);
}
template <typename T> bool same(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!same(a[k], b[k])) return false;
  }
  return true;
}

template <int D> void check_same_state(const SceneState<D>& read, const SceneState<D>& written) {
  CHECK(same(read.box.lower_m, written.box.lower_m));
  CHECK(same(read.box.upper_m, written.box.upper_m));
  CHECK(same(read.box.periodic, written.box.periodic));
  CHECK(same(read.parameters.sphere_contact, written.parameters.sphere_contact));
  CHECK(same(read.parameters.wall_contact, written.parameters.wall_contact));
  CHECK(same(read.parameters.coulomb.stiffness_n_m, written.parameters.coulomb.stiffness_n_m));
  CHECK(same(read.parameters.coulomb.range_m, written.parameters.coulomb.range_m));
  CHECK(same(read.parameters.bond_rest_overlap_m, written.parameters.bond_rest_overlap_m));
  CHECK(same(read.parameters.background_damping_kg_s, written.parameters.background_damping_kg_s));
  const Particles<D>& r = read.particles;
  const Particles<D>& w = written.particles;
  CHECK(same(r.position, w.position));
  CHECK(same(r.velocity, w.velocity));
  CHECK(same(r.force, w.force));
  CHECK(same(r.angular_velocity, w.angular_velocity));
  CHECK(same(r.torque, w.torque));
  CHECK(same(r.radius, w.radius));
  CHECK(same(r.mass, w.mass));
  CHECK(same(r.inverse_mass, w.inverse_mass));
  CHECK(same(r.inverse_inertia, w.inverse_inertia));
  CHECK(same(r.rod, w.rod));
  CHECK(same(r.charge, w.charge));
  CHECK(same(read.bonds, written.bonds));
  CHECK(same(read.bond_tangential_spring_m, written.bond_tangential_spring_m));
  CHECK(same(read.bond_rolling_spring_m, written.bond_rolling_spring_m));
  CHECK(same(read.walls, written.walls));
  CHECK(same(read.pair_history, written.pair_history));
  CHECK(same(read.wall_history, written.wall_history));
  CHECK(same(read.time_s, written.time_s));
  CHECK(read.step == written.step);
  CHECK(read.forces_current == written.forces_current);
}

template <int D> bool any_loaded(const std::vector<Vec<D>>& springs) {
  return std::any_of(springs.begin(), springs.end(), [](const Vec<D>& s) { return !s.isZero(0.0); });
}

template <int D> void check_round_trip(const fs::path& file) {
  const SystemSettings settings = settings_with_threads(1);
  System<D> system(dense_scene<D>(), settings);
  system.run(300);
  const SceneState<D> written = system.state();
  // Without loaded springs the history part of the comparison would compare empty lists.
  REQUIRE(!written.pair_history.empty());
  REQUIRE(!written.wall_history.empty());
  REQUIRE(any_loaded(written.bond_tangential_spring_m));
  REQUIRE(any_loaded(written.bond_rolling_spring_m));
  const auto pressed = [](const Wall<D>& w) { return !w.force_n.isZero(); };
  REQUIRE(std::any_of(written.walls.begin(), written.walls.end(), pressed));

  write_snapshot(file, system, settings);
  CHECK(snapshot_dimension(file) == D);
  const Snapshot<D> snapshot = read_snapshot<D>(file);
  check_same_state(snapshot.state, written);
  CHECK(same(snapshot.settings.time_step_s, system.time_step_s()));
  CHECK(same(snapshot.settings.time_step_fraction, settings.time_step_fraction));
  CHECK(same(snapshot.settings.skin_m, settings.skin_m));
  CHECK(snapshot.settings.threads == settings.threads);
}

// Runs n + m steps in one go and n steps, snapshot, m steps in a System built from the file.
template <int D>
void check_continuation(int threads, const fs::path& file, const SceneState<D>& scene = dense_scene<D>(),
                        double skin_m = 0.01e-6) {
  constexpr std::uint64_t before = 250;
  constexpr std::uint64_t after = 350;
  SystemSettings settings = settings_with_threads(threads);
  settings.skin_m = skin_m;
  System<D> uninterrupted(scene, settings);
  uninterrupted.run(before);
  write_snapshot(file, uninterrupted, settings);
  const std::uint64_t rebuilds_at_snapshot = uninterrupted.neighbour_rebuilds();
  uninterrupted.run(after);
  REQUIRE(uninterrupted.neighbour_rebuilds() > rebuilds_at_snapshot + 2);

  const Snapshot<D> snapshot = read_snapshot<D>(file);
  System<D> resumed(snapshot.state, snapshot.settings);
  resumed.run(after);
  const Particles<D>& r = resumed.particles();
  const Particles<D>& u = uninterrupted.particles();
  CHECK(same(r.position, u.position));
  CHECK(same(r.velocity, u.velocity));
  CHECK(same(r.angular_velocity, u.angular_velocity));
  CHECK(same(r.force, u.force));
  CHECK(same(r.torque, u.torque));
  CHECK(same(resumed.walls(), uninterrupted.walls()));
  CHECK(same(resumed.time_s(), uninterrupted.time_s()));
  CHECK(resumed.step_count() == uninterrupted.step_count());

  // The comparison is sharp: evaluating the forces once more at the restart (loading every spring
  // by one extra step) already changes the trajectory.
  SceneState<D> recomputed = snapshot.state;
  recomputed.forces_current = false;
  System<D> reloaded(recomputed, snapshot.settings);
  reloaded.run(after);
  CHECK_FALSE(same(reloaded.particles().position, u.position));
}

} // namespace

TEST_CASE("a 2-D snapshot of loaded rods between walls reads back bit for bit", "[dem][snapshot]") {
  const ScratchFolder scratch("snapshot-round-trip-2d");
  check_round_trip<2>(scratch / "rows.h5");
  CHECK(entries(scratch) == 2); // the snapshot and its XDMF index, no temporary file
}

TEST_CASE("a 3-D periodic snapshot reads back bit for bit", "[dem][snapshot]") {
  const ScratchFolder scratch("snapshot-round-trip-3d");
  check_round_trip<3>(scratch / "crossed.h5");
}

TEST_CASE("a 2-D run continued from a snapshot repeats the uninterrupted run exactly", "[dem][snapshot]") {
  const ScratchFolder scratch("snapshot-continue-2d");
  for (int threads : {1, 2}) {
    INFO("threads: " << threads);
    check_continuation<2>(threads, scratch / ("rows-" + std::to_string(threads) + ".h5"));
  }
}

// The pair loop applies a batch's touching pairs before its Coulomb-only ones; the sums must not
// depend on where the batches of the list (rebuilt at other steps after the restart) begin.
TEST_CASE("a run of many charged rods continued from a snapshot repeats the uninterrupted run exactly",
          "[dem][snapshot]") {
  const ScratchFolder scratch("snapshot-continue-many");
  const SceneState<2> scene = stacked_rows_2d(20.0);
  REQUIRE(scene.particles.size() == 360);
  for (int threads : {1, 2}) {
    INFO("threads: " << threads);
    // The default skin (0.2 R): the list holds many pairs that do not interact yet.
    check_continuation<2>(threads, scratch / ("stacked-" + std::to_string(threads) + ".h5"), scene, 0.1e-6);
  }
}

TEST_CASE("a 3-D periodic run continued from a snapshot repeats the uninterrupted run exactly", "[dem][snapshot]") {
  const ScratchFolder scratch("snapshot-continue-3d");
  for (int threads : {1, 2}) {
    INFO("threads: " << threads);
    check_continuation<3>(threads, scratch / ("crossed-" + std::to_string(threads) + ".h5"));
  }
}

TEST_CASE("a snapshot that cannot be written throws and leaves no file", "[dem][snapshot]") {
  const ScratchFolder scratch("snapshot-unwritable");
  const System<2> system(squeezed_rows_2d(), {});
  std::ofstream(scratch / "plain-file") << "a file, not a folder\n";
  const fs::path missing_folder = scratch / "missing" / "snap.h5";
  const fs::path under_a_file = scratch / "plain-file" / "snap.h5";
  for (const fs::path& file : {missing_folder, under_a_file}) {
    REQUIRE_THROWS_WITH(write_snapshot(file, system, {}),
                        Catch::Contains("cannot write snapshot '" + file.string() + "'") &&
                            Catch::Contains("cannot create the HDF5 file"));
  }
  // The temporary file is complete here and only the rename fails: it must be removed.
  fs::create_directories(scratch / "a-folder" / "inside");
  REQUIRE_THROWS_WITH(write_snapshot(scratch / "a-folder", system, {}), Catch::Contains("cannot rename"));
  CHECK(entries(scratch) == 2); // plain-file and a-folder
}

TEST_CASE("reading a file that is not a snapshot names the file and the reason", "[dem][snapshot]") {
  const ScratchFolder scratch("snapshot-not-a-snapshot");
  const fs::path text = scratch / "notes.h5";
  std::ofstream(text) << "time,voltage\n0,1\n";
  CHECK_THROWS_WITH(read_snapshot<2>(text),
                    Catch::Contains("'" + text.string() + "'") && Catch::Contains("not an HDF5 file"));
  CHECK_THROWS_WITH(snapshot_dimension(scratch / "absent.h5"), Catch::Contains("does not exist"));

  const fs::path cut = scratch / "cut.h5";
  write_snapshot(cut, System<2>(squeezed_rows_2d(), {}), {});
  fs::resize_file(cut, fs::file_size(cut) / 2);
  CHECK_THROWS_WITH(read_snapshot<2>(cut), Catch::Contains("cannot read snapshot '" + cut.string() + "'"));
}

TEST_CASE("a 2-D snapshot read as 3-D is refused with both dimensions", "[dem][snapshot]") {
  const ScratchFolder scratch("snapshot-wrong-dimension");
  const fs::path file = scratch / "rows.h5";
  write_snapshot(file, System<2>(squeezed_rows_2d(), {}), {});
  CHECK(snapshot_dimension(file) == 2);
  CHECK_THROWS_WITH(read_snapshot<3>(file), Catch::Contains("'" + file.string() + "'") &&
                                                Catch::Contains("attribute 'dimension'") &&
                                                Catch::Contains("2-D run, read as 3-D"));
}

TEST_CASE("a snapshot comes with an XDMF index that points at its datasets", "[snapshot]") {
  const ScratchFolder scratch("snapshot-xdmf");
  const System<2> system(squeezed_rows_2d(), {});
  write_snapshot(scratch / "rows.h5", system, {});
  std::ifstream in(scratch / "rows.h5.xdmf");
  REQUIRE(in);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string xdmf = text.str();
  const std::string n = std::to_string(system.particles().size());
  CHECK_THAT(xdmf, Catch::Contains("NumberOfElements=\"" + n + "\"") && Catch::Contains("GeometryType=\"XY\"") &&
                       Catch::Contains("Dimensions=\"" + n + " 2\"") &&
                       Catch::Contains("rows.h5:/particles/position") && Catch::Contains("rows.h5:/particles/radius"));
  CHECK(entries(scratch) == 2); // the snapshot and its index, no partial files
}
