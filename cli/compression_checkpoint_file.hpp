#pragma once
// The checkpoint of a `benderlab compress` run (experiments::CompressionCheckpoint) as files in its
// output folder, so `benderlab compress SCENE --output DIR --resume` can go on with it:
// DIR/checkpoint.json holds the stage, the records and milestones so far, the text of the scene
// file it ran, and the name, step and checksum of the snapshot of the system it belongs to,
// DIR/checkpoint_a.h5 or DIR/checkpoint_b.h5 in turn. A new checkpoint is written beside the last
// one, and the last removed only once the JSON naming the new one is complete: a stop at any
// moment (kill -9, a second Ctrl-C, a full disk) leaves the last complete checkpoint. Numbers are
// written with 17 significant digits, so a resumed run continues from exactly the values it
// stopped at.
#include "benderlab/dem/snapshot.hpp"
#include "benderlab/experiments/compression_run.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace benderlab::cli {

struct CompressionCheckpointFile {
  std::string scene_text; // the scene file as it was run
  experiments::CompressionCheckpoint checkpoint;
  std::string snapshot;            // its system's snapshot, a file name in the same folder
  std::uint64_t snapshot_step = 0; // the step the snapshot holds
  std::string snapshot_checksum;   // FNV-1a 64 of the snapshot's bytes, in hex
};

std::filesystem::path checkpoint_json_path(const std::filesystem::path& output_dir);

// Writes the checkpoints of one run into its output folder.
class CompressionCheckpointWriter {
public:
  CompressionCheckpointWriter(std::filesystem::path output_dir, std::string scene_text, dem::SystemSettings settings);
  void write(const experiments::CompressionCheckpoint& checkpoint, const dem::System<2>& system);
  std::vector<std::filesystem::path> files() const; // the JSON and snapshot of the last write
  std::uint64_t written() const { return written_; }

private:
  std::filesystem::path dir_;
  std::string scene_text_;
  dem::SystemSettings settings_;
  std::string current_; // the snapshot the JSON names ("" before the first write)
  std::uint64_t written_ = 0;
};

struct ResumableCheckpoint {
  CompressionCheckpointFile file;
  dem::Snapshot<2> snapshot;
};

// The checkpoint in `output_dir` and its snapshot, checked against each other (the snapshot's
// checksum and step): throws std::runtime_error naming the file and what is missing, malformed or
// changed (a flipped bit, another run's snapshot).
ResumableCheckpoint read_checkpoint(const std::filesystem::path& output_dir);

// Removes a checkpoint's files (JSON, both snapshots and their .xdmf, and any partial write of them).
void remove_checkpoint(const std::filesystem::path& output_dir);

} // namespace benderlab::cli
