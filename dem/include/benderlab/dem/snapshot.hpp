#pragma once
// Snapshots of a DEM run (issue #4): one HDF5 file holding everything a run needs to continue, the
// scene state with its contact history and the settings with the realised time step, so that
//   const Snapshot<2> s = read_snapshot<2>(file);
//   System<2> resumed(s.state, s.settings);
// continues the written run bit for bit (with the same thread count: forces are summed per thread).
// docs/snapshot-format.md describes the file layout. The serial HDF5 library is not thread-safe:
// call these from one thread at a time.
#include "benderlab/dem/system.hpp"

#include <filesystem>

namespace benderlab::dem {

inline constexpr const char* snapshot_format_name = "benderlab DEM snapshot";
inline constexpr int snapshot_format_version = 1;

template <int D> struct Snapshot {
  SceneState<D> state;     // forces_current is true: particles.force/torque hold F(t)
  SystemSettings settings; // time_step_s is the realised step of the run that wrote the file
};

// Writes system.state() and `settings` with time_step_s set to system.time_step_s() (so a default
// step chosen from the scene is not chosen again, perhaps differently) to `<file>.tmp-<pid>` and
// renames it to `file` when complete. Throws std::runtime_error naming the file and what failed;
// the temporary file is then removed and an existing `file` keeps its old contents.
template <int D>
void write_snapshot(const std::filesystem::path& file, const System<D>& system, const SystemSettings& settings);

// 2 or 3: the dimension of the run in the file. Throws std::runtime_error as read_snapshot does.
int snapshot_dimension(const std::filesystem::path& file);

// Throws std::runtime_error naming the file and the dataset or attribute when the file is missing,
// not HDF5, of another format, version or dimension, or when a dataset is missing or has the wrong
// shape, element type, unit or an index out of range. Physical validity is left to System.
template <int D> Snapshot<D> read_snapshot(const std::filesystem::path& file);

} // namespace benderlab::dem
