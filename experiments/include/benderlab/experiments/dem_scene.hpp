#pragma once
// DEM scene files (TOML; the format is docs/scene-format.md): the settings of a run and its
// initial state, ready for dem::System<2> (pseudo-2-D, x-z plane) or dem::System<3>.
#include "benderlab/dem/system.hpp"
#include "benderlab/experiments/scene_error.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <variant>

namespace benderlab::experiments {

struct DemRunSettings {
  int dimension = 3;                    // 2: pseudo-2-D in the x-z plane, 3: 3-D
  double duration_s = 0.0;              // exactly one of duration_s and steps is set (> 0)
  std::uint64_t steps = 0;
  std::uint64_t record_every_steps = 1; // a sample every this many steps, plus the first and last
  dem::SystemSettings system;           // time step (0: a fraction of the collision time), skin, threads
};

// The most steps a scene run may take: 1e12 steps of two spheres are about a day of one core, and
// a count from a tiny time step (a stiffness of 1e300) must not overflow.
inline constexpr double max_run_steps = 1e12;

// The steps a run takes at time step dt: `steps`, or the duration rounded up to whole steps.
// Throws std::invalid_argument above max_run_steps.
std::uint64_t run_steps(const DemRunSettings& run, double time_step_s);

using DemState = std::variant<dem::SceneState<2>, dem::SceneState<3>>;

struct DemScene {
  std::filesystem::path file;
  std::string title; // the file stem when the scene gives none
  DemRunSettings run;
  DemState state;    // spheres of [[sphere]] first (file order), then those of each [[rod]]
};

// Throws SceneError "file:line:column: key: what is wrong" for a syntax error, an unknown key, a
// value of the wrong type or length, a missing required key or a value the engine would refuse.
DemScene load_dem_scene(const std::filesystem::path& file);
// The same from text already read; `file` names it in messages and gives the default title.
DemScene parse_dem_scene(std::string_view text, const std::filesystem::path& file);

} // namespace benderlab::experiments
