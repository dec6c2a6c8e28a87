#include "benderlab/experiments/dem_recording.hpp"

#include "benderlab/dem/run_errors.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace benderlab::experiments {
namespace {

template <int D> struct PairGeometry {
  double overlap_m;
  dem::Vec<D> normal; // unit, from sphere 0 towards sphere 1
};

template <int D> PairGeometry<D> pair_geometry(const dem::Box<D>& box, const dem::Particles<D>& p) {
  const dem::Vec<D> branch = dem::minimum_image(box, dem::Vec<D>(p.position[1] - p.position[0]));
  const double distance = branch.norm();
  return {p.radius[0] + p.radius[1] - distance, branch / distance};
}

// Linear interpolation of the time at which the overlap crossed zero during the last step.
double crossing_time(double previous_overlap, double overlap, double time_s, double dt) {
  const double fraction = previous_overlap / (previous_overlap - overlap);
  return time_s - dt * (1.0 - fraction);
}

template <int D> dem::System<D> make_system(const DemScene& scene, const dem::SceneState<D>& initial) {
  try {
    return dem::System<D>(initial, scene.run.system);
  } catch (const std::invalid_argument& e) {
    throw SceneError(scene.file.string() + ": " + e.what());
  }
}

// The run's steps, refused before any work when they are too many or their record would not fit
// in memory.
std::uint64_t steps_of(const DemScene& scene, double time_step_s) {
  try {
    const std::uint64_t steps = run_steps(scene.run, time_step_s);
    const double samples = static_cast<double>(steps / scene.run.record_every_steps + 2);
    const double bytes = samples * static_cast<double>(sizeof(DemSample));
    const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
    if (bytes > 0.5 * memory) {
      std::ostringstream msg;
      msg << std::setprecision(3) << "run: " << steps << " steps recorded every " << scene.run.record_every_steps
          << " make " << samples << " samples, " << bytes / 1e9 << " GB, more than half of this machine's "
          << memory / 1e9 << " GB; raise record_every_steps";
      throw std::invalid_argument(msg.str());
    }
    return steps;
  } catch (const std::invalid_argument& e) {
    throw SceneError(scene.file.string() + ": " + e.what());
  }
}

template <int D> DemRecording record(const DemScene& scene, const dem::SceneState<D>& initial,
                                     const RunProgress& progress) {
  dem::System<D> system = make_system(scene, initial);
  DemRecording rec;
  rec.time_step_s = system.time_step_s();
  rec.steps = steps_of(scene, rec.time_step_s);
  rec.stiffest_interaction = system.time_step().interactions[system.time_step().stiffest].name;
  rec.two_spheres = initial.particles.size() == 2 && initial.walls.empty();

  const auto sample = [&] {
    DemSample s;
    s.time_s = system.time_s();
    s.step = system.step_count();
    s.energies = system.energies();
    if (rec.two_spheres) {
      const PairGeometry<D> pair = pair_geometry(initial.box, system.particles());
      s.overlap_m = pair.overlap_m;
      s.normal_force_n = system.particles().force[1].dot(pair.normal);
    }
    return s;
  };
  const std::uint64_t every = scene.run.record_every_steps;
  rec.samples.reserve(rec.steps / every + 2);
  rec.samples.push_back(sample());
  double previous_overlap = rec.samples.front().overlap_m;
  rec.largest_overlap_m = previous_overlap;
  const std::uint64_t report_every = std::max<std::uint64_t>(1, rec.steps / 200);
  try {
    for (std::uint64_t k = 1; k <= rec.steps; ++k) {
      system.step();
      if (rec.two_spheres) {
        const double overlap = pair_geometry(initial.box, system.particles()).overlap_m;
        rec.largest_overlap_m = std::max(rec.largest_overlap_m, overlap);
        if (!rec.contact_start_s && previous_overlap <= 0.0 && overlap > 0.0) {
          rec.contact_start_s = crossing_time(previous_overlap, overlap, system.time_s(), rec.time_step_s);
        } else if (rec.contact_start_s && !rec.contact_end_s && previous_overlap > 0.0 && overlap <= 0.0) {
          rec.contact_end_s = crossing_time(previous_overlap, overlap, system.time_s(), rec.time_step_s);
        }
        previous_overlap = overlap;
      }
      if (k % every == 0 || k == rec.steps) rec.samples.push_back(sample());
      if (progress && (k % report_every == 0 || k == rec.steps)) progress(k, rec.steps);
    }
  } catch (const dem::InstabilityError& e) {
    throw std::runtime_error(scene.file.string() + ": " + e.what());
  }
  rec.final_state = system.state();
  return rec;
}

void append(std::string& out, double v) {
  std::array<char, 32> buffer{};
  const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v).ptr;
  out.append(buffer.data(), end);
}

} // namespace

DemRecording record_dem_run(const DemScene& scene, const RunProgress& progress) {
  return std::visit([&](const auto& initial) { return record(scene, initial, progress); }, scene.state);
}

std::string recording_csv(const DemRecording& recording) {
  std::string out = "time_s,step,kinetic_j,translational_kinetic_j,rotational_kinetic_j,elastic_j,"
                    "normal_elastic_j,tangential_elastic_j,rolling_elastic_j,coulomb_j,bond_j,total_j";
  out += recording.two_spheres ? ",overlap_m,normal_force_n\n" : "\n";
  for (const DemSample& s : recording.samples) {
    const dem::Energies& e = s.energies;
    append(out, s.time_s);
    out += ',' + std::to_string(s.step);
    for (double v : {e.kinetic_j(), e.translational_kinetic_j, e.rotational_kinetic_j, e.elastic_j(),
                     e.normal_elastic_j, e.tangential_elastic_j, e.rolling_elastic_j, e.coulomb_j, e.bond_j,
                     e.total_j()}) {
      out += ',';
      append(out, v);
    }
    if (recording.two_spheres) {
      for (double v : {s.overlap_m, s.normal_force_n}) {
        out += ',';
        append(out, v);
      }
    }
    out += '\n';
  }
  return out;
}

} // namespace benderlab::experiments
