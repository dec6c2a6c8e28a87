#include "compression_checkpoint_file.hpp"
#include "json_text.hpp"

#include "atomic_file.hpp"

#include <nlohmann/json.hpp>

#include <array>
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
constexpr int format_version = 1;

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

} // namespace

std::filesystem::path checkpoint_json_path(const std::filesystem::path& output_dir) {
  return output_dir / "interrupted.json";
}

std::filesystem::path checkpoint_snapshot_path(const std::filesystem::path& output_dir) {
  return output_dir / "snapshot_interrupted.h5";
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
               {"scene_text", content.scene_text}};
  write_file_atomically(file, json_text(j, 1) + "\n");
}

CompressionCheckpointFile read_checkpoint_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read (no interrupted run to resume here?)");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    const json j = json::parse(text.str());
    if (j.at("format") != format_name || j.at("version") != format_version) {
      throw std::runtime_error("not a " + std::string(format_name) + " of version " + std::to_string(format_version));
    }
    CompressionCheckpointFile content;
    content.scene_text = j.at("scene_text").get<std::string>();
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

} // namespace benderlab::cli
