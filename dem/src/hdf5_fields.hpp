#pragma once
// The fields of C++ structs as HDF5 datasets, one dataset per field and named after it. FieldWriter
// and FieldReader have the same methods (const references in one, references in the other), so a
// single function template describes a layout and serves both directions: names, shapes and units
// are written down once.
//   value:  a scalar (double, integers, bool as 0/1 in 8 bits)
//   vector: a Vec<R>, shape {R}
//   flags:  std::array<bool, R>, shape {R} of 0/1
//   rows:   std::vector of scalars (shape {n}) or of Vec<R> (shape {n, R})
//   column: one member of every record of a std::vector of structs, as rows
//   text:   a text attribute of the group; count: the size of a std::vector as attribute "count"
// `expected` rows, when given, is checked in both directions (it is a count fixed by an earlier field).
#include "benderlab/dem/geometry.hpp"
#include "hdf5_dataset.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace benderlab::dem::hdf5 {

// A row of a `rows` dataset: a scalar element, or Vec<R> of doubles stored as R columns.
template <typename Row> struct RowLayout {
  using Element = Row;
  static constexpr std::size_t columns = 0; // one-dimensional dataset
};
template <int R> struct RowLayout<Vec<R>> {
  using Element = double;
  static constexpr std::size_t columns = R;
};

// What the reader and writer share: the file, the group they address, and errors naming a dataset.
class FieldGroup {
public:
  FieldGroup(hid_t file, std::string path) : file_(file), path_(std::move(path)) {}
  const std::string& path() const { return path_; }
  std::string dataset_path(const std::string& name) const { return child_path(path_, name); }
  [[noreturn]] void refuse(const std::string& name, const std::string& what) const {
    throw std::runtime_error("dataset '" + dataset_path(name) + "': " + what);
  }
  void require_rows(const std::string& name, std::size_t rows, std::optional<std::size_t> expected) const {
    if (expected && rows != *expected) {
      refuse(name, std::to_string(rows) + " rows, expected " + std::to_string(*expected));
    }
  }

protected:
  hid_t file_;
  std::string path_;
};

class FieldWriter : public FieldGroup {
public:
  using FieldGroup::FieldGroup;

  FieldWriter group(const std::string& name) const {
    create_group(file_, dataset_path(name));
    return {file_, dataset_path(name)};
  }

  template <typename T> void value(const std::string& name, const T& v, const std::string& unit) const {
    write_dataset(file_, dataset_path(name), {}, std::vector<T>{v}, unit);
  }
  void value(const std::string& name, const bool& v, const std::string& unit) const {
    value(name, std::uint8_t{v}, unit);
  }

  template <int R> void vector(const std::string& name, const Vec<R>& v, const std::string& unit) const {
    write_dataset(file_, dataset_path(name), {R}, std::vector<double>(v.data(), v.data() + R), unit);
  }

  template <std::size_t R> void flags(const std::string& name, const std::array<bool, R>& v) const {
    std::vector<std::uint8_t> stored(v.begin(), v.end());
    write_dataset(file_, dataset_path(name), {R}, stored, "1");
  }

  template <typename Row>
  void rows(const std::string& name, const std::vector<Row>& v, const std::string& unit,
            std::optional<std::size_t> expected = {}) const {
    require_rows(name, v.size(), expected);
    constexpr std::size_t columns = RowLayout<Row>::columns;
    if constexpr (columns == 0) {
      write_dataset(file_, dataset_path(name), {v.size()}, v, unit);
    } else {
      std::vector<double> flat;
      flat.reserve(v.size() * columns);
      for (const Row& row : v) flat.insert(flat.end(), row.data(), row.data() + columns);
      write_dataset(file_, dataset_path(name), {v.size(), columns}, flat, unit);
    }
  }

  template <typename Record, typename Field>
  void column(const std::string& name, const std::vector<Record>& records, Field Record::*field,
              const std::string& unit, std::optional<std::size_t> expected = {}) const {
    std::vector<Field> values;
    values.reserve(records.size());
    for (const Record& r : records) values.push_back(r.*field);
    rows(name, values, unit, expected);
  }

  void text(const std::string& name, const std::string& v) const { write_text_attribute(file_, path_, name, v); }

  template <typename Item> void count(const std::vector<Item>& items) const {
    write_integer_attribute(file_, path_, "count", static_cast<std::int64_t>(items.size()));
  }
};

class FieldReader : public FieldGroup {
public:
  using FieldGroup::FieldGroup;

  FieldReader group(const std::string& name) const { return {file_, dataset_path(name)}; }

  template <typename T> void value(const std::string& name, T& v, const std::string& unit) const {
    Shape shape;
    const std::vector<T> stored = read_dataset<T>(file_, dataset_path(name), unit, shape);
    if (!shape.empty()) refuse(name, "shape " + describe_shape(shape) + ", expected a scalar");
    v = stored.front();
  }
  void value(const std::string& name, bool& v, const std::string& unit) const {
    std::uint8_t stored = 0;
    value(name, stored, unit);
    v = to_bool(name, stored);
  }

  template <int R> void vector(const std::string& name, Vec<R>& v, const std::string& unit) const {
    const std::vector<double> stored = read_shaped<double>(name, unit, {R});
    v = Eigen::Map<const Vec<R>>(stored.data());
  }

  template <std::size_t R> void flags(const std::string& name, std::array<bool, R>& v) const {
    const std::vector<std::uint8_t> stored = read_shaped<std::uint8_t>(name, "1", {R});
    for (std::size_t k = 0; k < R; ++k) v[k] = to_bool(name, stored[k]);
  }

  template <typename Row>
  void rows(const std::string& name, std::vector<Row>& v, const std::string& unit,
            std::optional<std::size_t> expected = {}) const {
    using Element = typename RowLayout<Row>::Element;
    constexpr std::size_t columns = RowLayout<Row>::columns;
    Shape shape;
    std::vector<Element> stored = read_dataset<Element>(file_, dataset_path(name), unit, shape);
    const bool shape_ok = columns == 0 ? shape.size() == 1 : shape.size() == 2 && shape[1] == columns;
    if (!shape_ok) {
      const std::string wanted =
          columns == 0 ? "one dimension" : "two dimensions with " + std::to_string(columns) + " columns";
      refuse(name, "shape " + describe_shape(shape) + ", expected " + wanted);
    }
    require_rows(name, shape[0], expected);
    if constexpr (columns == 0) {
      v = std::move(stored);
    } else {
      v.resize(shape[0]);
      for (std::size_t i = 0; i < v.size(); ++i) v[i] = Eigen::Map<const Row>(stored.data() + i * columns);
    }
  }

  // Without `expected`, the column sets the number of records.
  template <typename Record, typename Field>
  void column(const std::string& name, std::vector<Record>& records, Field Record::*field, const std::string& unit,
              std::optional<std::size_t> expected = {}) const {
    std::vector<Field> values;
    rows(name, values, unit, expected);
    if (!expected) records.resize(values.size());
    for (std::size_t i = 0; i < records.size(); ++i) records[i].*field = values[i];
  }

  void text(const std::string& name, std::string& v) const { v = read_text_attribute(file_, path_, name); }

  template <typename Item> void count(std::vector<Item>& items) const {
    const std::int64_t stored = read_integer_attribute(file_, path_, "count");
    if (stored < 0) {
      throw std::runtime_error("attribute 'count' of '" + path_ + "': " + std::to_string(stored) + " is negative");
    }
    items.resize(static_cast<std::size_t>(stored));
  }

private:
  template <typename T>
  std::vector<T> read_shaped(const std::string& name, const std::string& unit, const Shape& expected) const {
    Shape shape;
    std::vector<T> stored = read_dataset<T>(file_, dataset_path(name), unit, shape);
    if (shape != expected) refuse(name, "shape " + describe_shape(shape) + ", expected " + describe_shape(expected));
    return stored;
  }
  bool to_bool(const std::string& name, std::uint8_t stored) const {
    if (stored > 1) refuse(name, "holds " + std::to_string(stored) + " where 0 or 1 (false or true) belongs");
    return stored == 1;
  }
};

} // namespace benderlab::dem::hdf5
