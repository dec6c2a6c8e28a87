#pragma once
// The checkpoint of an interrupted `benderlab compress` run (experiments::CompressionCheckpoint) as
// a JSON file beside the run's snapshot, so `benderlab compress SCENE --output DIR --resume` can go
// on with it: DIR/interrupted.json holds the stage, the records and milestones so far and the text
// of the scene file it ran; DIR/snapshot_interrupted.h5 the system. Numbers are written with 17
// significant digits, so a resumed run continues from exactly the values it stopped at.
#include "benderlab/experiments/compression_run.hpp"

#include <filesystem>
#include <string>

namespace benderlab::cli {

struct CompressionCheckpointFile {
  std::string scene_text; // the scene file as it was run
  experiments::CompressionCheckpoint checkpoint;
};

std::filesystem::path checkpoint_json_path(const std::filesystem::path& output_dir);
std::filesystem::path checkpoint_snapshot_path(const std::filesystem::path& output_dir);

// Written whole or not at all (atomic_file.hpp).
void write_checkpoint_file(const std::filesystem::path& file, const CompressionCheckpointFile& content);

// Throws std::runtime_error naming the file and what is missing or malformed.
CompressionCheckpointFile read_checkpoint_file(const std::filesystem::path& file);

} // namespace benderlab::cli
