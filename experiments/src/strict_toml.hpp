#pragma once
// Strict reading of a TOML scene file. Each table first declares the keys it takes, and any other
// key is refused right away, before a value is read: a misspelt key is reported as unknown (with
// the keys the table takes), never as a missing one or silently replaced by its default. Values
// are then taken through typed getters. Errors are SceneError "file:line:column: table.key: what
// is wrong", at the value at fault, or at the table header for a key that is missing.
//
// Kept private (toml++ stays out of the public headers); cli/unsat_scene.cpp would profit from
// it too once the library exports toml++.
#include "benderlab/experiments/scene_error.hpp"

#include <toml++/toml.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace benderlab::experiments {

struct TomlDocument {
  std::string file; // as it appears in messages
  toml::table root;
};

// Throws SceneError with the parser's line and column for a syntax error.
// The whole text of a scene file; throws SceneError naming the file when it cannot be read.
std::string read_scene_file(const std::filesystem::path& file);

std::shared_ptr<const TomlDocument> parse_toml(std::string_view text, const std::filesystem::path& file);

class StrictTable {
public:
  explicit StrictTable(std::shared_ptr<const TomlDocument> document); // the root table
  StrictTable(std::shared_ptr<const TomlDocument> document, const toml::table& table, std::string name);

  // Declares the keys of this table and throws for the first other key, in file order. Every
  // getter below takes only declared keys (std::logic_error otherwise: a reader bug).
  void take_only(std::initializer_list<std::string_view> keys);

  bool has(std::string_view key);
  double number(std::string_view key); // finite; integers are accepted
  std::optional<double> optional_number(std::string_view key);
  std::int64_t integer(std::string_view key);
  std::optional<std::int64_t> optional_integer(std::string_view key);
  std::optional<std::string> optional_string(std::string_view key);
  std::optional<bool> optional_bool(std::string_view key);
  // `length` numbers (0: any number), `layout` says what they are, e.g. "[x, z]".
  std::vector<double> numbers(std::string_view key, std::size_t length, std::string_view layout);
  std::optional<std::vector<double>> optional_numbers(std::string_view key, std::size_t length,
                                                      std::string_view layout);
  std::optional<std::vector<bool>> optional_bools(std::string_view key, std::size_t length,
                                                  std::string_view layout);
  std::optional<StrictTable> optional_table(std::string_view key);
  std::vector<StrictTable> table_array(std::string_view key); // [[key]] tables, in file order

  // At the value of `key` when it is present, else at the table header.
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;
  [[noreturn]] void fail_here(const std::string& what) const; // at the table header
  const std::string& name() const { return name_; }

private:
  const toml::node* find(std::string_view key); // a declared key
  const toml::node& require(std::string_view key);
  [[noreturn]] void fail_at(const toml::source_region& where, std::string_view key, const std::string& what) const;
  std::string qualified(std::string_view key) const;

  std::shared_ptr<const TomlDocument> document_;
  const toml::table* table_;
  std::string name_; // "" for the root, "run", "sphere[2]", ...
  std::set<std::string, std::less<>> declared_;
};

// Checked values shared by the scene readers; each fails at the value with the number found.
std::string number_text(double value); // as the messages print it
double positive(StrictTable& t, std::string_view key);
double non_negative_or(StrictTable& t, std::string_view key, double fallback);
std::uint64_t positive_count(StrictTable& t, std::string_view key, std::int64_t value);
double positive_or(StrictTable& t, std::string_view key, double fallback);
std::uint64_t optional_count(StrictTable& t, std::string_view key, std::uint64_t fallback);
std::uint64_t optional_seed(StrictTable& t, std::string_view key, std::uint64_t fallback); // an integer >= 0
StrictTable required_table(StrictTable& parent, std::string_view key);

} // namespace benderlab::experiments
