#include "strict_toml.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace benderlab::experiments {
namespace {

std::string type_name(const toml::node& node) {
  switch (node.type()) {
  case toml::node_type::table: return "a table";
  case toml::node_type::array: return "an array";
  case toml::node_type::string: return "a string";
  case toml::node_type::integer: return "an integer";
  case toml::node_type::floating_point: return "a floating-point number";
  case toml::node_type::boolean: return "a boolean";
  case toml::node_type::date:
  case toml::node_type::time:
  case toml::node_type::date_time: return "a date or time";
  case toml::node_type::none: break;
  }
  return "nothing";
}

std::string location(const std::string& file, const toml::source_region& where) {
  std::ostringstream s;
  s << file << ':' << where.begin.line << ':' << where.begin.column;
  return s.str();
}

} // namespace

std::string read_scene_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError(file.string() + ": cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::shared_ptr<const TomlDocument> parse_toml(std::string_view text, const std::filesystem::path& file) {
  auto document = std::make_shared<TomlDocument>();
  document->file = file.string();
  try {
    document->root = toml::parse(text, std::string_view(document->file));
  } catch (const toml::parse_error& e) {
    throw SceneError(location(document->file, e.source()) + ": " + std::string(e.description()));
  }
  return document;
}

StrictTable::StrictTable(std::shared_ptr<const TomlDocument> document)
    : document_(std::move(document)), table_(&document_->root) {}

StrictTable::StrictTable(std::shared_ptr<const TomlDocument> document, const toml::table& table, std::string name)
    : document_(std::move(document)), table_(&table), name_(std::move(name)) {}

std::string StrictTable::qualified(std::string_view key) const {
  return name_.empty() ? std::string(key) : name_ + "." + std::string(key);
}

void StrictTable::fail_at(const toml::source_region& where, std::string_view key, const std::string& what) const {
  throw SceneError(location(document_->file, where) + ": " + qualified(key) + ": " + what);
}

void StrictTable::fail(std::string_view key, const std::string& what) const {
  const toml::node* node = table_->get(key);
  fail_at(node ? node->source() : table_->source(), key, what);
}

void StrictTable::fail_here(const std::string& what) const {
  throw SceneError(location(document_->file, table_->source()) + ": " + (name_.empty() ? "scene" : name_) + ": " +
                   what);
}

const toml::node* StrictTable::find(std::string_view key) {
  if (declared_.find(key) == declared_.end()) {
    throw std::logic_error("scene reader: key '" + qualified(key) + "' read but not declared by take_only");
  }
  return table_->get(key);
}

const toml::node& StrictTable::require(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) fail_at(table_->source(), key, "missing (required)");
  return *node;
}

bool StrictTable::has(std::string_view key) { return find(key) != nullptr; }

std::optional<double> StrictTable::optional_number(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_number()) fail(key, "expected a number, found " + type_name(*node));
  const double value = *node->value<double>();
  if (!std::isfinite(value)) fail(key, "expected a finite number");
  return value;
}

double StrictTable::number(std::string_view key) {
  require(key);
  return *optional_number(key);
}

std::optional<std::int64_t> StrictTable::optional_integer(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_integer()) fail(key, "expected an integer, found " + type_name(*node));
  return node->as_integer()->get();
}

std::int64_t StrictTable::integer(std::string_view key) {
  require(key);
  return *optional_integer(key);
}

std::optional<std::string> StrictTable::optional_string(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_string()) fail(key, "expected a string, found " + type_name(*node));
  return node->as_string()->get();
}

std::optional<bool> StrictTable::optional_bool(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_boolean()) fail(key, "expected true or false, found " + type_name(*node));
  return node->as_boolean()->get();
}

std::optional<std::vector<double>> StrictTable::optional_numbers(std::string_view key, std::size_t length,
                                                                 std::string_view layout) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  const toml::array* array = node->as_array();
  if (!array) fail(key, "expected an array of numbers " + std::string(layout) + ", found " + type_name(*node));
  if (length != 0 && array->size() != length) {
    fail(key, "expected " + std::to_string(length) + " numbers " + std::string(layout) + ", found " +
                  std::to_string(array->size()));
  }
  std::vector<double> values;
  for (const toml::node& element : *array) {
    if (!element.is_number()) {
      fail_at(element.source(), key, "expected numbers " + std::string(layout) + ", found " + type_name(element));
    }
    values.push_back(*element.value<double>());
    if (!std::isfinite(values.back())) fail_at(element.source(), key, "expected finite numbers");
  }
  return values;
}

std::vector<double> StrictTable::numbers(std::string_view key, std::size_t length, std::string_view layout) {
  require(key);
  return *optional_numbers(key, length, layout);
}

std::optional<std::vector<bool>> StrictTable::optional_bools(std::string_view key, std::size_t length,
                                                             std::string_view layout) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  const toml::array* array = node->as_array();
  if (!array) fail(key, "expected an array of booleans " + std::string(layout) + ", found " + type_name(*node));
  if (array->size() != length) {
    fail(key, "expected " + std::to_string(length) + " booleans " + std::string(layout) + ", found " +
                  std::to_string(array->size()));
  }
  std::vector<bool> values;
  for (const toml::node& element : *array) {
    if (!element.is_boolean()) {
      fail_at(element.source(), key, "expected true or false, found " + type_name(element));
    }
    values.push_back(element.as_boolean()->get());
  }
  return values;
}

std::optional<StrictTable> StrictTable::optional_table(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  const toml::table* table = node->as_table();
  if (!table) fail(key, "expected a table [" + qualified(key) + "], found " + type_name(*node));
  return StrictTable(document_, *table, qualified(key));
}

std::vector<StrictTable> StrictTable::table_array(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return {};
  const toml::array* array = node->as_array();
  if (!array || !array->is_array_of_tables()) {
    fail(key, "expected tables [[" + qualified(key) + "]], found " + type_name(*node));
  }
  std::vector<StrictTable> tables;
  for (const toml::node& element : *array) {
    tables.emplace_back(document_, *element.as_table(), qualified(key) + "[" + std::to_string(tables.size()) + "]");
  }
  return tables;
}

void StrictTable::take_only(std::initializer_list<std::string_view> keys) {
  declared_.insert(keys.begin(), keys.end());
  const toml::key* first_unknown = nullptr;
  const auto earlier = [](const toml::source_position& a, const toml::source_position& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  };
  for (const auto& [key, value] : *table_) {
    if (declared_.count(key.str()) != 0) continue;
    if (!first_unknown || earlier(key.source().begin, first_unknown->source().begin)) first_unknown = &key;
  }
  if (!first_unknown) return;
  std::string takes;
  for (const std::string_view k : keys) takes += (takes.empty() ? "" : ", ") + std::string(k);
  fail_at(first_unknown->source(), first_unknown->str(),
          "unknown key (" + (name_.empty() ? std::string("the top level") : name_) + " takes " + takes + ")");
}

std::string number_text(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

double positive(StrictTable& t, std::string_view key) {
  const double v = t.number(key);
  if (!(v > 0.0)) t.fail(key, "must be > 0, found " + number_text(v));
  return v;
}

double non_negative_or(StrictTable& t, std::string_view key, double fallback) {
  const auto v = t.optional_number(key);
  if (v && !(*v >= 0.0)) t.fail(key, "must be >= 0, found " + number_text(*v));
  return v.value_or(fallback);
}

std::uint64_t positive_count(StrictTable& t, std::string_view key, std::int64_t value) {
  if (value < 1) t.fail(key, "must be an integer >= 1, found " + std::to_string(value));
  return static_cast<std::uint64_t>(value);
}

double positive_or(StrictTable& t, std::string_view key, double fallback) {
  return t.has(key) ? positive(t, key) : fallback;
}

std::uint64_t optional_count(StrictTable& t, std::string_view key, std::uint64_t fallback) {
  const auto v = t.optional_integer(key);
  return v ? positive_count(t, key, *v) : fallback;
}

std::uint64_t optional_seed(StrictTable& t, std::string_view key, std::uint64_t fallback) {
  const auto v = t.optional_integer(key);
  if (v && *v < 0) t.fail(key, "must be an integer >= 0, found " + std::to_string(*v));
  return v ? static_cast<std::uint64_t>(*v) : fallback;
}

StrictTable required_table(StrictTable& parent, std::string_view key) {
  auto t = parent.optional_table(key);
  if (!t) parent.fail(key, "table [" + std::string(key) + "] missing (required)");
  return std::move(*t);
}

} // namespace benderlab::experiments
