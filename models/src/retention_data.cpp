#include "benderlab/models/retention_data.hpp"

#include "invalid_input.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <string_view>

namespace benderlab::models {

namespace {

enum class Role { where, water, path };

enum class Quantity { reservoir_height, average_suction, water_volume, water_mass, path };

struct KnownColumn {
  std::string_view name;
  Role role;
  Quantity quantity;
  double to_si; // value in the column times this is in m, Pa, m3 or kg
};

constexpr std::array known_columns{
    KnownColumn{"reservoir_height_m", Role::where, Quantity::reservoir_height, 1.0},
    KnownColumn{"reservoir_height_cm", Role::where, Quantity::reservoir_height, 1e-2},
    KnownColumn{"reservoir_height_mm", Role::where, Quantity::reservoir_height, 1e-3},
    KnownColumn{"suction_pa", Role::where, Quantity::average_suction, 1.0},
    KnownColumn{"suction_kpa", Role::where, Quantity::average_suction, 1e3},
    KnownColumn{"water_volume_m3", Role::water, Quantity::water_volume, 1.0},
    KnownColumn{"water_volume_cm3", Role::water, Quantity::water_volume, 1e-6},
    KnownColumn{"water_mass_kg", Role::water, Quantity::water_mass, 1.0},
    KnownColumn{"water_mass_g", Role::water, Quantity::water_mass, 1e-3},
    KnownColumn{"path", Role::path, Quantity::path, 1.0},
};

constexpr const char* where_names =
    "reservoir_height_m, reservoir_height_cm, reservoir_height_mm, suction_pa or suction_kpa";
constexpr const char* water_names =
    "water_volume_m3, water_volume_cm3, water_mass_kg or water_mass_g";

const char* names_of(Role role) {
  switch (role) {
  case Role::where: return where_names;
  case Role::water: return water_names;
  case Role::path: break;
  }
  return "path";
}

struct Field {
  std::string_view text;
  std::size_t column; // 1-based, of the first character after leading blanks
};

std::vector<Field> split_fields(std::string_view line) {
  std::vector<Field> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = std::min(line.find(',', start), line.size());
    std::string_view text = line.substr(start, comma - start);
    const std::size_t lead = std::min(text.find_first_not_of(" \t"), text.size());
    text.remove_prefix(lead);
    text = text.substr(0, text.find_last_not_of(" \t") + 1);
    fields.push_back({text, start + lead + 1});
    if (comma == line.size()) return fields;
    start = comma + 1;
  }
}

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  const auto lower = [](char c) {
    return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  };
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                            [&](char x, char y) { return lower(x) == lower(y); });
}

struct ChosenColumn {
  std::size_t index;
  KnownColumn known;
};

struct Layout {
  std::size_t fields;
  std::array<std::optional<ChosenColumn>, 3> by_role; // indexed by Role
};

// Reads lines, skipping blank and '#' lines; messages start with "source:line:column".
class LineReader {
public:
  LineReader(std::istream& text, const std::string& source) : text_(text), source_(source) {}

  bool next() {
    while (std::getline(text_, line_)) {
      ++number_;
      if (!line_.empty() && line_.back() == '\r') line_.pop_back();
      const std::size_t first = line_.find_first_not_of(" \t");
      if (first != std::string::npos && line_[first] != '#') return true;
    }
    return false;
  }
  std::string_view line() const { return line_; }
  std::size_t end_column() const { return line_.size() + 1; }

  template <class... Parts>
  [[noreturn]] void fail(std::size_t column, const Parts&... parts) const {
    throw_invalid_input(source_, ":", number_, ":", column, ": ", parts...);
  }

private:
  std::istream& text_;
  const std::string& source_;
  std::string line_;
  std::size_t number_ = 0;
};

Layout read_header(const LineReader& reader) {
  const std::vector<Field> fields = split_fields(reader.line());
  Layout layout{fields.size(), {}};
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const auto known =
        std::find_if(known_columns.begin(), known_columns.end(), [&](const KnownColumn& k) {
          return equal_ignoring_case(k.name, fields[i].text);
        });
    if (known == known_columns.end()) continue; // extra columns (time, notes, ...) are allowed
    auto& chosen = layout.by_role[static_cast<std::size_t>(known->role)];
    if (chosen)
      reader.fail(fields[i].column, "column '", fields[i].text, "' repeats the column '",
                  fields[chosen->index].text, "': give exactly one of ", names_of(known->role));
    chosen = ChosenColumn{i, *known};
  }
  for (Role role : {Role::where, Role::water, Role::path})
    if (!layout.by_role[static_cast<std::size_t>(role)])
      reader.fail(1, "the header names none of ", names_of(role),
                  " (e.g. reservoir_height_m,water_volume_m3,path)");
  return layout;
}

double read_number(const LineReader& reader, const Field& field, const ChosenColumn& chosen) {
  double value = 0.0;
  const char* end = field.text.data() + field.text.size();
  const auto [stop, error] = std::from_chars(field.text.data(), end, value);
  if (field.text.empty() || error != std::errc() || stop != end || !std::isfinite(value))
    reader.fail(field.column, "expected a number for ", chosen.known.name, ", found '", field.text,
                "'");
  return value * chosen.known.to_si;
}

struct Row {
  WaterVolumeMeasurement measurement;
  bool wetting;
};

Row read_row(const LineReader& reader, const Layout& layout, const Specimen& specimen) {
  const std::vector<Field> fields = split_fields(reader.line());
  if (fields.size() != layout.fields)
    reader.fail(fields.size() < layout.fields ? reader.end_column() : fields[layout.fields].column,
                "expected ", layout.fields, " fields as in the header, found ", fields.size());
  const ChosenColumn& where = *layout.by_role[static_cast<std::size_t>(Role::where)];
  const ChosenColumn& water = *layout.by_role[static_cast<std::size_t>(Role::water)];
  const Field& path = fields[layout.by_role[static_cast<std::size_t>(Role::path)]->index];

  Row row{};
  const double position = read_number(reader, fields[where.index], where);
  row.measurement.reservoir_height_m =
      where.known.quantity == Quantity::average_suction
          ? reservoir_height_for_average_suction_m(specimen, position)
          : position;
  const double amount = read_number(reader, fields[water.index], water);
  if (amount < 0.0)
    reader.fail(fields[water.index].column, "expected ", water.known.name, " >= 0, found ",
                fields[water.index].text);
  row.measurement.water_volume_m3 = water.known.quantity == Quantity::water_mass
                                        ? amount / specimen.water_density_kg_per_m3
                                        : amount;
  if (equal_ignoring_case(path.text, "wetting"))
    row.wetting = true;
  else if (!equal_ignoring_case(path.text, "drying"))
    reader.fail(path.column, "expected path drying or wetting, found '", path.text, "'");
  return row;
}

} // namespace

WettingStart wetting_start(const RetentionData& data, std::size_t slices) {
  if (data.drying.empty())
    throw_invalid_input("wetting start (eq. 2.6): no drying measurements, so no reversal");
  const auto deepest =
      std::max_element(data.drying.begin(), data.drying.end(), [](const auto& a, const auto& b) {
        return a.reservoir_height_m < b.reservoir_height_m;
      });
  return {deepest->reservoir_height_m, slices};
}

RetentionData parse_retention_csv(std::istream& text, const std::string& source_name,
                                  const Specimen& specimen) {
  LineReader reader(text, source_name);
  if (!reader.next())
    throw_invalid_input(source_name,
                        ": no header line (e.g. reservoir_height_m,water_volume_m3,path)");
  const Layout layout = read_header(reader);
  RetentionData data;
  while (reader.next()) {
    const Row row = read_row(reader, layout, specimen);
    if (!row.wetting && !data.wetting.empty())
      reader.fail(1, "a drying row after the wetting path: one drying-wetting cycle per file");
    (row.wetting ? data.wetting : data.drying).push_back(row.measurement);
  }
  if (data.drying.empty() && data.wetting.empty())
    throw_invalid_input(source_name, ": no data rows after the header");
  return data;
}

RetentionData read_retention_csv(const std::filesystem::path& file, const Specimen& specimen) {
  std::ifstream stream(file);
  if (!stream) throw_invalid_input(file.string(), ": cannot open the file");
  return parse_retention_csv(stream, file.string(), specimen);
}

} // namespace benderlab::models
