#include "benderlab/dem/snapshot.hpp"

#include "benderlab/version.hpp"
#include "hdf5_atomic_file.hpp"
#include "hdf5_fields.hpp"
#include "xdmf.hpp"


#include <fstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace benderlab::dem {
namespace {

using hdf5::FieldReader;
using hdf5::FieldWriter;

// The layout, written once for both directions: Io is a FieldWriter visiting const objects or a
// FieldReader filling mutable ones. Dataset names are the C++ member names.

template <typename Io, typename Contact> void visit_contact(const Io& io, Contact& c) {
  io.value("normal_stiffness_n_m", c.normal_stiffness_n_m, "N/m");
  io.value("normal_damping_kg_s", c.normal_damping_kg_s, "kg/s");
  io.value("tangential_stiffness_n_m", c.tangential_stiffness_n_m, "N/m");
  io.value("tangential_damping_kg_s", c.tangential_damping_kg_s, "kg/s");
  io.value("friction_coefficient", c.friction_coefficient, "1");
  io.value("rolling_stiffness_n_m", c.rolling_stiffness_n_m, "N/m");
  io.value("rolling_damping_kg_s", c.rolling_damping_kg_s, "kg/s");
  io.value("rolling_friction_coefficient", c.rolling_friction_coefficient, "1");
}

template <typename Io, typename Parameters> void visit_parameters(const Io& io, Parameters& p) {
  visit_contact(io.group("sphere_contact"), p.sphere_contact);
  visit_contact(io.group("wall_contact"), p.wall_contact);
  const Io coulomb = io.group("coulomb");
  coulomb.value("stiffness_n_m", p.coulomb.stiffness_n_m, "N/m");
  coulomb.value("range_m", p.coulomb.range_m, "m");
  io.value("bond_rest_overlap_m", p.bond_rest_overlap_m, "m");
  io.value("background_damping_kg_s", p.background_damping_kg_s, "kg/s");
}

template <typename Io, typename Spheres> void visit_particles(const Io& io, Spheres& p) {
  io.rows("position", p.position, "m");
  const std::size_t n = p.position.size();
  io.rows("velocity", p.velocity, "m/s", n);
  io.rows("force", p.force, "N", n);
  io.rows("angular_velocity", p.angular_velocity, "rad/s", n);
  io.rows("torque", p.torque, "N m", n);
  io.rows("radius", p.radius, "m", n);
  io.rows("mass", p.mass, "kg", n);
  io.rows("inverse_mass", p.inverse_mass, "1/kg", n);
  io.rows("inverse_inertia", p.inverse_inertia, "1/(kg m^2)", n);
  io.rows("rod", p.rod, "1", n);
  io.rows("charge", p.charge, "1", n);
}

template <typename Io, typename Scene> void visit_bonds(const Io& io, Scene& s) {
  io.column("first", s.bonds, &Bond::first, "1");
  const std::size_t count = s.bonds.size();
  io.column("second", s.bonds, &Bond::second, "1", count);
  io.rows("tangential_spring_m", s.bond_tangential_spring_m, "m");
  io.rows("rolling_spring_m", s.bond_rolling_spring_m, "m");
  // A new scene may leave the bond springs empty (unloaded); a running one has one per bond.
  for (const auto& [name, size] : {std::pair{"tangential_spring_m", s.bond_tangential_spring_m.size()},
                                   std::pair{"rolling_spring_m", s.bond_rolling_spring_m.size()}}) {
    if (size != 0 && size != count) {
      io.refuse(name, std::to_string(size) + " rows, expected 0 or one per bond (" + std::to_string(count) + ")");
    }
  }
}

template <typename Io, typename OneWall> void visit_wall(const Io& io, OneWall& wall) {
  io.text("name", wall.name);
  io.vector("normal", wall.normal, "1");
  io.value("offset_m", wall.offset_m, "m");
  io.vector("force_n", wall.force_n, "N");
  const Io motion = io.group("motion");
  motion.value("velocity_m_s", wall.motion.velocity_m_s, "m/s");
  motion.rows("times_s", wall.motion.times_s, "s");
  motion.rows("offsets_m", wall.motion.offsets_m, "m", wall.motion.times_s.size());
}

template <typename Io, typename Records> void visit_springs(const Io& io, Records& records, std::size_t count) {
  using Record = typename std::remove_const_t<Records>::value_type;
  io.column("tangential_spring_m", records, &Record::tangential_spring_m, "m", count);
  io.column("rolling_spring_m", records, &Record::rolling_spring_m, "m", count);
}

template <int D, typename Io, typename Scene> void visit_scene(const Io& root, Scene& s) {
  const Io box = root.group("box");
  box.vector("lower_m", s.box.lower_m, "m");
  box.vector("upper_m", s.box.upper_m, "m");
  box.flags("periodic", s.box.periodic);
  visit_parameters(root.group("parameters"), s.parameters);
  visit_particles(root.group("particles"), s.particles);
  visit_bonds(root.group("bonds"), s);

  const Io walls = root.group("walls");
  walls.count(s.walls);
  for (std::size_t w = 0; w < s.walls.size(); ++w) visit_wall(walls.group(std::to_string(w)), s.walls[w]);

  const Io pairs = root.group("pair_history");
  pairs.column("first", s.pair_history, &PairHistory<D>::first, "1");
  pairs.column("second", s.pair_history, &PairHistory<D>::second, "1", s.pair_history.size());
  visit_springs(pairs, s.pair_history, s.pair_history.size());
  const Io near_walls = root.group("wall_history");
  near_walls.column("wall", s.wall_history, &WallHistory<D>::wall, "1");
  near_walls.column("sphere", s.wall_history, &WallHistory<D>::sphere, "1", s.wall_history.size());
  visit_springs(near_walls, s.wall_history, s.wall_history.size());

  root.value("time_s", s.time_s, "s");
  root.value("step", s.step, "1");
  root.value("forces_current", s.forces_current, "1");
}

template <typename Io, typename Settings> void visit_settings(const Io& io, Settings& s) {
  io.value("time_step_s", s.time_step_s, "s");
  io.value("time_step_fraction", s.time_step_fraction, "1");
  io.value("skin_m", s.skin_m, "m");
  io.value("threads", s.threads, "1");
}

void write_header(hid_t file, int dimension) {
  hdf5::write_text_attribute(file, "/", "format", snapshot_format_name);
  hdf5::write_integer_attribute(file, "/", "format_version", snapshot_format_version);
  hdf5::write_integer_attribute(file, "/", "dimension", dimension);
  hdf5::write_text_attribute(file, "/", "axes", dimension == 2 ? "x z" : "x y z");
  hdf5::write_text_attribute(file, "/", "writer", std::string("benderlab ") + benderlab::version);
}

// Checks format name and version; returns the dimension.
int read_header(hid_t file) {
  std::string format;
  try {
    format = hdf5::read_text_attribute(file, "/", "format");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("not a ") + snapshot_format_name + " (" + e.what() + ")");
  }
  if (format != snapshot_format_name) {
    throw std::runtime_error("attribute 'format' of '/' is '" + format + "', expected '" + snapshot_format_name +
                             "'");
  }
  const std::int64_t version = hdf5::read_integer_attribute(file, "/", "format_version");
  if (version != snapshot_format_version) {
    throw std::runtime_error("attribute 'format_version' of '/' is " + std::to_string(version) +
                             "; this build reads version " + std::to_string(snapshot_format_version));
  }
  const std::int64_t dimension = hdf5::read_integer_attribute(file, "/", "dimension");
  if (dimension != 2 && dimension != 3) {
    throw std::runtime_error("attribute 'dimension' of '/' is " + std::to_string(dimension) + ", expected 2 or 3");
  }
  return static_cast<int>(dimension);
}

// Indices that would make System fail without saying which file was wrong.
template <typename Records, typename Field>
void require_indices_below(const Records& records, Field member, std::size_t limit, const std::string& dataset,
                           const std::string& of_what) {
  for (std::size_t k = 0; k < records.size(); ++k) {
    const std::size_t index = records[k].*member;
    if (index >= limit) {
      throw std::runtime_error("dataset '" + dataset + "': row " + std::to_string(k) + " names " + of_what + " " +
                               std::to_string(index) + " of " + std::to_string(limit));
    }
  }
}

template <int D> void check_indices(const SceneState<D>& s) {
  const std::size_t n = s.particles.size();
  require_indices_below(s.bonds, &Bond::first, n, "/bonds/first", "sphere");
  require_indices_below(s.bonds, &Bond::second, n, "/bonds/second", "sphere");
  require_indices_below(s.pair_history, &PairHistory<D>::first, n, "/pair_history/first", "sphere");
  require_indices_below(s.pair_history, &PairHistory<D>::second, n, "/pair_history/second", "sphere");
  require_indices_below(s.wall_history, &WallHistory<D>::wall, s.walls.size(), "/wall_history/wall", "wall");
  require_indices_below(s.wall_history, &WallHistory<D>::sphere, n, "/wall_history/sphere", "sphere");
}

// The viewer's index of the snapshot, `<file>.xdmf`, written whole or not at all like the snapshot.
template <int D> void write_xdmf_beside(const std::filesystem::path& file, const SceneState<D>& state) {
  const std::filesystem::path xdmf = std::filesystem::path(file).concat(".xdmf");
  const std::filesystem::path partial = std::filesystem::path(xdmf).concat(".partial");
  {
    std::ofstream out(partial, std::ios::binary);
    out << snapshot_xdmf(file.filename().string(), D, state.particles.size(), state.time_s);
    if (!out) throw std::runtime_error("cannot write '" + xdmf.string() + "'");
  }
  std::filesystem::rename(partial, xdmf);
}

} // namespace

template <int D>
void write_snapshot(const std::filesystem::path& file, const System<D>& system, const SystemSettings& settings) {
  try {
    const SceneState<D> state = system.state();
    SystemSettings realised = settings;
    realised.time_step_s = system.time_step_s();
    hdf5::write_file_atomically(file, [&](hid_t out) {
      const FieldWriter root(out, "/");
      write_header(out, D);
      visit_scene<D>(root, state);
      visit_settings(root.group("settings"), std::as_const(realised));
    });
    write_xdmf_beside(file, state);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write snapshot '" + file.string() + "': " + e.what());
  }
}

int snapshot_dimension(const std::filesystem::path& file) {
  const hdf5::QuietErrors quiet;
  try {
    const hdf5::Handle in = hdf5::open_file(file);
    return read_header(in.get());
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read snapshot '" + file.string() + "': " + e.what());
  }
}

template <int D> Snapshot<D> read_snapshot(const std::filesystem::path& file) {
  const hdf5::QuietErrors quiet;
  try {
    const hdf5::Handle in = hdf5::open_file(file);
    const int dimension = read_header(in.get());
    if (dimension != D) {
      throw std::runtime_error("attribute 'dimension' of '/': the file holds a " + std::to_string(dimension) +
                               "-D run, read as " + std::to_string(D) + "-D (snapshot_dimension tells which)");
    }
    Snapshot<D> snapshot;
    const FieldReader root(in.get(), "/");
    visit_scene<D>(root, snapshot.state);
    visit_settings(root.group("settings"), snapshot.settings);
    check_indices(snapshot.state);
    return snapshot;
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read snapshot '" + file.string() + "': " + e.what());
  }
}

template void write_snapshot(const std::filesystem::path&, const System<2>&, const SystemSettings&);
template void write_snapshot(const std::filesystem::path&, const System<3>&, const SystemSettings&);
template Snapshot<2> read_snapshot<2>(const std::filesystem::path&);
template Snapshot<3> read_snapshot<3>(const std::filesystem::path&);

} // namespace benderlab::dem
