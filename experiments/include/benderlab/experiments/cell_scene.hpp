#pragma once
// Periodic cell scenes (TOML; docs/scene-format.md, "Periodic cell scenes"): a 3-D cube of spheres
// with periodic boundaries (dem/periodic_cell.hpp) made as a gas, compressed isotropically at a
// strain rate, relaxed and compressed one-dimensionally in z (thesis Appendix B 8.2).
#include "benderlab/dem/periodic_cell.hpp"
#include "benderlab/dem/stages.hpp"
#include "benderlab/dem/system.hpp"
#include "benderlab/experiments/scene_error.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace benderlab::experiments {

struct CellScene {
  std::filesystem::path file;
  std::string title;                       // the file stem when the scene gives none
  dem::InteractionParameters parameters;   // background damping 0: every stage sets its own
  dem::SphereCellSettings cell;
  dem::CellIsotropicSettings isotropic;
  dem::RelaxationSettings relaxation;
  dem::CellOedometerSettings oedometer;
  dem::SystemSettings system;              // time step, skin, threads
  std::uint64_t record_every_steps = 10000; // a record every this many steps, and at every stage end
};

// Throws SceneError "file:line:column: key: what is wrong" for a syntax error, an unknown key, a
// value of the wrong type, a missing required key or a value out of range.
CellScene load_cell_scene(const std::filesystem::path& file);
// The same from text already read; `file` names it in messages and gives the default title.
CellScene parse_cell_scene(std::string_view text, const std::filesystem::path& file);

} // namespace benderlab::experiments
