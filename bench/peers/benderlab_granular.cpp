// The benderlab half of the LAMMPS comparison (bench/peers/compare_lammps.sh): runs a packing
// written by make_packing.py with the contact law of lammps_granular.in and prints its throughput.
//
//   benderlab_granular --packing FILE --steps N [--threads T] [--time-step S]
//
// Scene: the spheres of FILE in its doubly periodic pseudo-2-D box [0, Lx] x [0, Lz], density
// 2605 kg/m^3; kn 1e3 N/m, kt = 2/7 kn, gamma_n 5.7e-8 kg/s, gamma_t = 2/7 gamma_n, mu 0.3; no
// rolling resistance, charges, bonds or walls; skin 0.1e-6 m; time step 0.02 of the shortest
// collision time unless --time-step gives one (s). Output: one "name value" line each, SI units;
// only the N steps are timed (steady_clock), not reading the file or building the scene.
#include "benderlab/dem/system.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace {

using namespace benderlab::dem;

constexpr double density_kg_m3 = 2605.0;
constexpr double skin_m = 0.1e-6;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Arguments {
  std::filesystem::path packing;
  std::uint64_t steps = 0;
  int threads = 1;
  double time_step_s = 0.0; // 0: the default fraction of the collision time
};

// True when the whole of text is one number (no sign prefix "+", no trailing characters).
template <class Number> bool parse_number(std::string_view text, Number& value) {
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  return error == std::errc() && stop == end;
}

Arguments parse_arguments(int argc, char** argv) {
  Arguments a;
  bool have_steps = false;
  for (int k = 1; k < argc; ++k) {
    const std::string_view option = argv[k];
    if (k + 1 >= argc) throw UsageError("option " + std::string(option) + " needs a value");
    const std::string_view value = argv[++k];
    const auto refuse = [&](const char* what) {
      throw UsageError(std::string(option) + " " + std::string(value) + ": " + what);
    };
    if (option == "--packing") {
      a.packing = std::filesystem::path(value);
    } else if (option == "--steps") {
      if (!parse_number(value, a.steps) || a.steps == 0) refuse("must be a positive whole number");
      have_steps = true;
    } else if (option == "--threads") {
      if (!parse_number(value, a.threads) || a.threads < 1) refuse("must be a whole number >= 1");
    } else if (option == "--time-step") {
      if (!parse_number(value, a.time_step_s) || !(a.time_step_s > 0.0)) refuse("must be a time step > 0 s");
    } else {
      throw UsageError("unknown option " + std::string(option));
    }
  }
  if (a.packing.empty()) throw UsageError("--packing FILE is required");
  if (!have_steps) throw UsageError("--steps N is required");
  return a;
}

struct PackedSphere {
  Vec<2> position_m;
  Vec<2> velocity_m_s;
  double radius_m;
};

struct Packing {
  double box_x_m = 0.0;
  double box_z_m = 0.0;
  std::vector<PackedSphere> spheres;
};

// Reads one packing file; every error names the file and line.
class PackingReader {
public:
  explicit PackingReader(std::filesystem::path path) : path_(std::move(path)), in_(path_) {
    if (std::filesystem::is_directory(path_)) throw std::runtime_error(path_.string() + ": is a directory");
    if (!in_) throw std::runtime_error(path_.string() + ": cannot open the packing file");
  }

  Packing read() {
    Packing packing;
    read_box_line(packing);
    const std::string header = next_line("the column header");
    if (header != "x_m,z_m,radius_m,vx_m_s,vz_m_s") {
      fail("expected the header 'x_m,z_m,radius_m,vx_m_s,vz_m_s', found '" + header + "'");
    }
    std::string line;
    while (read_line(line)) {
      if (line.empty()) continue;
      packing.spheres.push_back(parse_sphere(line, packing));
    }
    if (packing.spheres.empty()) fail("no spheres after the header");
    return packing;
  }

private:
  [[noreturn]] void fail(const std::string& what) const {
    std::ostringstream msg;
    msg << path_.string() << ":" << line_number_ << ": " << what;
    throw std::runtime_error(msg.str());
  }

  bool read_line(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++line_number_;
    if (!line.empty() && line.back() == '\r') line.pop_back(); // files written on Windows
    return true;
  }

  std::string next_line(const char* what) {
    std::string line;
    if (!read_line(line)) {
      ++line_number_;
      fail(std::string("file ends before ") + what);
    }
    return line;
  }

  // "# periodic box x_m=<Lx> z_m=<Lz>"
  void read_box_line(Packing& packing) {
    const std::string line = next_line("the box line");
    constexpr std::string_view prefix = "# periodic box x_m=";
    constexpr std::string_view between = " z_m=";
    const std::string_view text = line;
    const auto middle = text.find(between);
    if (!text.starts_with(prefix) || middle == std::string_view::npos ||
        !parse_number(text.substr(prefix.size(), middle - prefix.size()), packing.box_x_m) ||
        !parse_number(text.substr(middle + between.size()), packing.box_z_m)) {
      fail("expected '# periodic box x_m=<Lx> z_m=<Lz>', found '" + line + "'");
    }
    if (!(packing.box_x_m > 0.0) || !(packing.box_z_m > 0.0) || !std::isfinite(packing.box_x_m) ||
        !std::isfinite(packing.box_z_m)) {
      fail("box lengths must be finite and > 0 m");
    }
  }

  PackedSphere parse_sphere(const std::string& line, const Packing& packing) {
    double column[5];
    std::string_view rest = line;
    for (int c = 0; c < 5; ++c) {
      const auto comma = rest.find(',');
      const bool last = c == 4;
      if (last != (comma == std::string_view::npos)) fail("expected 5 comma-separated numbers: '" + line + "'");
      const std::string_view field = rest.substr(0, comma);
      if (!parse_number(field, column[c]) || !std::isfinite(column[c])) {
        fail("column " + std::to_string(c + 1) + " '" + std::string(field) + "' is not a finite number");
      }
      if (!last) rest.remove_prefix(comma + 1);
    }
    const PackedSphere s{{column[0], column[1]}, {column[3], column[4]}, column[2]};
    std::ostringstream why;
    if (!(s.radius_m > 0.0)) {
      why << "radius " << s.radius_m << " m must be > 0";
      fail(why.str());
    }
    const bool inside = s.position_m.x() >= 0.0 && s.position_m.x() < packing.box_x_m && s.position_m.y() >= 0.0 &&
                        s.position_m.y() < packing.box_z_m;
    if (!inside) {
      why << "sphere centre (" << s.position_m.x() << ", " << s.position_m.y()
          << ") m lies outside the periodic box [0, " << packing.box_x_m << ") x [0, " << packing.box_z_m << ") m";
      fail(why.str());
    }
    return s;
  }

  std::filesystem::path path_;
  std::ifstream in_;
  std::size_t line_number_ = 0;
};

// lammps_granular.in's law: linear spring-dashpot with tangential history and Coulomb friction.
InteractionParameters granular_law() {
  ContactParameters c;
  c.normal_stiffness_n_m = 1e3;
  c.normal_damping_kg_s = 5.7e-8;
  c.tangential_stiffness_n_m = 2.0 / 7.0 * c.normal_stiffness_n_m;
  c.tangential_damping_kg_s = 2.0 / 7.0 * c.normal_damping_kg_s;
  c.friction_coefficient = 0.3;
  InteractionParameters p;
  p.sphere_contact = c;
  p.wall_contact = c; // no walls, but the parameters must still be valid
  return p;
}

SceneState<2> granular_scene(const Packing& packing) {
  SceneState<2> scene;
  scene.box.lower_m = Vec<2>::Zero();
  scene.box.upper_m = {packing.box_x_m, packing.box_z_m};
  scene.box.periodic = {true, true};
  scene.parameters = granular_law();
  for (const PackedSphere& s : packing.spheres) {
    SphereSpec<2> sphere;
    sphere.position_m = s.position_m;
    sphere.velocity_m_s = s.velocity_m_s;
    sphere.radius_m = s.radius_m;
    sphere.density_kg_m3 = density_kg_m3;
    scene.particles.add(sphere);
  }
  return scene;
}

double contacts_per_sphere(const System<2>& system) {
  return 2.0 * static_cast<double>(system.mechanical_contact_count()) /
         static_cast<double>(system.particles().size());
}

int run(const Arguments& a) {
  SystemSettings settings;
  settings.skin_m = skin_m;
  settings.threads = a.threads;
  settings.time_step_s = a.time_step_s;
  System<2> system(granular_scene(PackingReader(a.packing).read()), settings);
  const double contacts_at_start = contacts_per_sphere(system);
  const std::uint64_t rebuilds_at_start = system.neighbour_rebuilds();

  const auto start = std::chrono::steady_clock::now();
  system.run(a.steps);
  const std::chrono::duration<double> loop_s = std::chrono::steady_clock::now() - start;

  const auto spheres = static_cast<double>(system.particles().size());
  const double particle_steps = spheres * static_cast<double>(a.steps);
  const Energies e = system.energies();
  std::cout.precision(10);
  std::cout << "spheres " << system.particles().size() << "\n"
            << "steps " << a.steps << "\n"
            << "threads " << a.threads << "\n"
            << "time_step_s " << system.time_step_s() << "\n"
            << "loop_wall_clock_s " << loop_s.count() << "\n"
            << "particle_steps_per_second " << particle_steps / loop_s.count() << "\n"
            << "ns_per_particle_step " << 1e9 * loop_s.count() / particle_steps << "\n"
            << "neighbour_rebuilds " << system.neighbour_rebuilds() - rebuilds_at_start << "\n"
            << "contacts_per_sphere_start " << contacts_at_start << "\n"
            << "contacts_per_sphere " << contacts_per_sphere(system) << "\n"
            << "kinetic_energy_translational_j " << e.translational_kinetic_j << "\n"
            << "kinetic_energy_rotational_j " << e.rotational_kinetic_j << "\n"
            << "kinetic_energy_j " << e.kinetic_j() << "\n";
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  try {
    return run(parse_arguments(argc, argv));
  } catch (const UsageError& e) {
    std::cerr << "benderlab_granular: " << e.what() << "\n"
              << "usage: benderlab_granular --packing FILE --steps N [--threads T] [--time-step S]\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "benderlab_granular: " << e.what() << "\n";
    return 1;
  }
}
