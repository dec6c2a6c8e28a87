#pragma once
// Compression scene files (TOML; docs/scene-format.md, "Compression scenes"): a pseudo-2-D clay
// specimen made by dem::generate_gas, prepared (isotropic compression, relaxation) and loaded
// one-dimensionally along a path of load and unload targets (thesis 3.4-3.5, issue #5).
#include "benderlab/dem/specimen.hpp"
#include "benderlab/dem/stages.hpp"
#include "benderlab/dem/system.hpp"
#include "benderlab/experiments/scene_error.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace benderlab::experiments {

// One leg of the oedometer path: move the top wall until the vertical stress reaches the target.
enum class LegDirection { load, unload };
struct OedometerLeg {
  LegDirection direction = LegDirection::load;
  double target_stress_pa = 0.0;
};

struct CompressionScene {
  std::filesystem::path file;
  std::string title;                          // the file stem when the scene gives none
  dem::InteractionParameters parameters;      // background damping 0: every stage sets its own
  dem::GasSettings specimen;
  dem::IsotropicCompressionSettings isotropic;
  dem::RelaxationSettings relaxation;
  dem::OneDimensionalSettings oedometer;      // target_stress_pa unused: the path gives the targets
  std::vector<OedometerLeg> path;             // in order; starts with a load
  std::vector<double> hold_points_pa;         // increasing; each on a loading leg of the path
  dem::SystemSettings system;                 // time step, skin, threads
  std::uint64_t record_every_steps = 10'000;  // a record every this many steps, and at every stage end
};

// The loading leg a hold point belongs to: the first leg of `path` that loads from the target of
// the leg before it (0 for the first) up to at least `stress_pa`; path.size() when none does.
std::size_t loading_leg_holding(const std::vector<OedometerLeg>& path, double stress_pa);

// Throws SceneError "file:line:column: key: what is wrong" for a syntax error, an unknown key, a
// value of the wrong type, a missing required key, a value out of range or a path entry that
// cannot follow the one before it.
CompressionScene load_compression_scene(const std::filesystem::path& file);
// The same from text already read; `file` names it in messages and gives the default title.
CompressionScene parse_compression_scene(std::string_view text, const std::filesystem::path& file);

} // namespace benderlab::experiments
