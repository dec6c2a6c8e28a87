#include "compression_checkpoint_file.hpp"
#include "json_text.hpp"

#include "atomic_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <iomanip>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace benderlab::cli {
namespace {

using json = nlohmann::ordered_json;
using experiments::CompressionRecord;
using experiments::Milestone;
using experiments::MilestoneKind;

constexpr const char* format_name = "benderlab compression checkpoint";
constexpr int format_version = 2; // 2: the snapshot's name, step and checksum
constexpr std::array<const char*, 2> snapshot_names{"checkpoint_a.h5", "checkpoint_b.h5"};

constexpr std::array<std::pair<MilestoneKind, const char*>, 4> kind_names{{{MilestoneKind::preparation, "preparation"},
                                                                            {MilestoneKind::hold, "hold"},
                                                                            {MilestoneKind::load_end, "load_end"},
                                                                            {MilestoneKind::unload_end, "unload_end"}}};

const char* kind_name(MilestoneKind kind) {
  for (const auto& [k, name] : kind_names) {
    if (k == kind) return name;
  }
  throw std::logic_error("compression checkpoint: unnamed milestone kind");
}

MilestoneKind kind_from(const std::string& name) {
  for (const auto& [k, text] : kind_names) {
    if (name == text) return k;
  }
  throw std::runtime_error("milestone kind '" + name + "' is none of preparation, hold, load_end, unload_end");
}

// Every record field under one name, for writing and reading alike.
template <class Record, class Visit> void visit_fields(Record& r, Visit&& visit) {
  visit("stage", r.stage);
  visit("step", r.step);
  visit("time_s", r.time_s);
  visit("void_ratio", r.void_ratio);
  visit("top_stress_pa", r.top_stress_pa);
  visit("bottom_stress_pa", r.bottom_stress_pa);
  visit("vertical_stress_pa", r.vertical_stress_pa);
  visit("horizontal_stress_pa", r.horizontal_stress_pa);
  visit("average_stress_zz_pa", r.average_stress_zz_pa);
  visit("average_stress_xx_pa", r.average_stress_xx_pa);
  visit("mechanical_per_rod", r.mechanical_per_rod);
  visit("long_range_per_rod", r.long_range_per_rod);
  visit("edge_to_face_contacts", r.edge_to_face_contacts);
  visit("kinetic_j", r.kinetic_j);
  visit("elastic_j", r.elastic_j);
}

// FNV-1a, 64 bits, of a file's bytes in hex: enough to tell a flipped bit or another file.
std::string file_checksum(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      hash ^= static_cast<unsigned char>(buffer[static_cast<std::size_t>(i)]);
      hash *= 0x100000001b3ULL;
    }
  }
  std::ostringstream hex;
  hex << std::hex << std::setw(16) << std::setfill('0') << hash;
  return hex.str();
}

void remove_snapshot(const std::filesystem::path& file) {
  std::error_code ec; // a file that is not there is fine
  for (const char* suffix : {"", ".xdmf", ".xdmf.partial"}) std::filesystem::remove(file.string() + suffix, ec);
  // A write stopped part-way leaves FILE.tmp-PID (dem/hdf5_atomic_file.cpp).
  const std::string stem = file.filename().string() + ".tmp-";
  for (const auto& entry : std::filesystem::directory_iterator(file.parent_path(), ec))
    if (entry.path().filename().string().rfind(stem, 0) == 0) std::filesystem::remove(entry.path(), ec);
}

void write_checkpoint_file(const std::filesystem::path& file, const CompressionCheckpointFile& content) {
  const experiments::CompressionCheckpoint& c = content.checkpoint;
  json records = json::array();
  for (const CompressionRecord& r : c.so_far.records) {
    json record = json::object();
    visit_fields(r, [&](const char* name, const auto& value) { record[name] = value; });
    records.push_back(std::move(record));
  }
  json milestones = json::array();
  for (const Milestone& m : c.so_far.milestones) {
    milestones.push_back({{"name", m.name}, {"kind", kind_name(m.kind)}, {"record", m.record}});
  }
  const json j{{"format", format_name},
               {"version", format_version},
               {"stage", c.stage},
               {"stage_from_pa", c.stage_from_pa},
               {"initial_void_ratio", c.so_far.initial_void_ratio},
               {"time_step_s", c.so_far.time_step_s},
               {"records", records},
               {"milestones", milestones},
               {"notes", c.so_far.notes},
               {"scene_text", content.scene_text},
               {"snapshot", content.snapshot},
               {"snapshot_step", content.snapshot_step},
               {"snapshot_checksum", content.snapshot_checksum}};
  write_file_atomically(file, json_text(j, 1) + "\n");
}

CompressionCheckpointFile read_checkpoint_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read (no checkpoint of a run to resume here?)");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    const json j = json::parse(text.str());
    if (j.at("format") != format_name || j.at("version") != format_version) {
      throw std::runtime_error("not a " + std::string(format_name) + " of version " + std::to_string(format_version));
    }
    CompressionCheckpointFile content;
    content.scene_text = j.at("scene_text").get<std::string>();
    content.snapshot = j.at("snapshot").get<std::string>();
    if (std::find(snapshot_names.begin(), snapshot_names.end(), content.snapshot) == snapshot_names.end())
      throw std::runtime_error("snapshot '" + content.snapshot + "' is none of checkpoint_a.h5, checkpoint_b.h5");
    content.snapshot_step = j.at("snapshot_step").get<std::uint64_t>();
    content.snapshot_checksum = j.at("snapshot_checksum").get<std::string>();
    experiments::CompressionCheckpoint& c = content.checkpoint;
    c.stage = j.at("stage").get<std::size_t>();
    c.stage_from_pa = j.at("stage_from_pa").get<double>();
    c.so_far.initial_void_ratio = j.at("initial_void_ratio").get<double>();
    c.so_far.time_step_s = j.at("time_step_s").get<double>();
    for (const json& record : j.at("records")) {
      CompressionRecord r;
      visit_fields(r, [&](const char* name, auto& value) { record.at(name).get_to(value); });
      c.so_far.records.push_back(std::move(r));
    }
    c.so_far.notes = j.at("notes").get<std::vector<std::string>>();
    for (const json& m : j.at("milestones")) {
      const std::size_t record = m.at("record").get<std::size_t>();
      if (record >= c.so_far.records.size()) {
        throw std::runtime_error("milestone record " + std::to_string(record) + " is beyond the " +
                                 std::to_string(c.so_far.records.size()) + " records");
      }
      c.so_far.milestones.push_back({m.at("name").get<std::string>(), kind_from(m.at("kind").get<std::string>()), record});
    }
    return content;
  } catch (const json::exception& error) {
    throw std::runtime_error(file.string() + ": " + error.what());
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(file.string() + ": " + error.what());
  }
}

} // namespace

std::filesystem::path checkpoint_json_path(const std::filesystem::path& output_dir) {
  return output_dir / "checkpoint.json";
}

CompressionCheckpointWriter::CompressionCheckpointWriter(std::filesystem::path output_dir, std::string scene_text,
                                                         dem::SystemSettings settings)
    : dir_(std::move(output_dir)), scene_text_(std::move(scene_text)), settings_(settings) {
  // Going on from a checkpoint here: write beside the snapshot it names.
  std::error_code ec;
  if (std::filesystem::exists(checkpoint_json_path(dir_), ec)) {
    try {
      current_ = read_checkpoint_file(checkpoint_json_path(dir_)).snapshot;
    } catch (const std::runtime_error&) {
      current_.clear(); // unreadable: the next write replaces it
    }
  }
}

void CompressionCheckpointWriter::write(const experiments::CompressionCheckpoint& checkpoint, const dem::System<2>& system) {
  const std::string next = current_ == snapshot_names[0] ? snapshot_names[1] : snapshot_names[0];
  remove_snapshot(dir_ / next); // a stale or partial one from an earlier stop
  dem::write_snapshot(dir_ / next, system, settings_);
  CompressionCheckpointFile content{scene_text_, checkpoint, next, system.step_count(), file_checksum(dir_ / next)};
  write_checkpoint_file(checkpoint_json_path(dir_), content);
  if (!current_.empty() && current_ != next) remove_snapshot(dir_ / current_);
  current_ = next;
  ++written_;
}

std::vector<std::filesystem::path> CompressionCheckpointWriter::files() const {
  if (current_.empty()) return {};
  return {checkpoint_json_path(dir_), dir_ / current_};
}

ResumableCheckpoint read_checkpoint(const std::filesystem::path& output_dir) {
  const std::filesystem::path json_file = checkpoint_json_path(output_dir);
  CompressionCheckpointFile file = read_checkpoint_file(json_file);
  const std::filesystem::path snapshot = output_dir / file.snapshot;
  const std::string checksum = file_checksum(snapshot);
  if (checksum != file.snapshot_checksum) {
    throw std::runtime_error(snapshot.string() + ": its checksum " + checksum + " is not the " + file.snapshot_checksum +
                             " that " + json_file.string() + " recorded: the snapshot has changed since (a damaged or "
                             "another run's file); run again without --resume");
  }
  dem::Snapshot<2> state = dem::read_snapshot<2>(snapshot);
  if (state.state.step != file.snapshot_step) {
    throw std::runtime_error(snapshot.string() + ": holds step " + std::to_string(state.state.step) + ", not the " +
                             std::to_string(file.snapshot_step) + " of " + json_file.string());
  }
  return {std::move(file), std::move(state)};
}

void remove_checkpoint(const std::filesystem::path& output_dir) {
  std::error_code ec;
  std::filesystem::remove(checkpoint_json_path(output_dir), ec);
  std::filesystem::remove(checkpoint_json_path(output_dir).string() + ".partial", ec);
  for (const char* name : snapshot_names) remove_snapshot(output_dir / name);
}

} // namespace benderlab::cli
