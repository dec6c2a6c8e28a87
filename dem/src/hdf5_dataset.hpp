#pragma once
// Files, groups, typed datasets and attributes of HDF5, addressed by absolute path inside the file
// ("/particles/position"), every failure a std::runtime_error naming the path. Each dataset carries
// a text attribute "unit"; readers refuse a dataset whose unit or element type is not the expected one.
#include "hdf5_handle.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace benderlab::dem::hdf5 {

using Shape = std::vector<hsize_t>; // {} is a scalar dataset

// Element types (stored little-endian): double, std::int8_t, std::uint8_t, std::int32_t,
// std::uint32_t, std::uint64_t.

// Creates (truncating) a file for writing.
Handle create_file(const std::filesystem::path& file);
// Opens a file read-only; refuses a missing file or one that is not HDF5 with that reason.
Handle open_file(const std::filesystem::path& file);

void create_group(hid_t file, const std::string& path);
// True when every component of the absolute path exists.
bool exists(hid_t file, const std::string& path);

template <typename T>
void write_dataset(hid_t file, const std::string& path, const Shape& shape, const std::vector<T>& values,
                   const std::string& unit);
// Reads the dataset's values in row-major order and sets `shape`.
template <typename T>
std::vector<T> read_dataset(hid_t file, const std::string& path, const std::string& unit, Shape& shape);

void write_text_attribute(hid_t file, const std::string& path, const std::string& name, const std::string& value);
std::string read_text_attribute(hid_t file, const std::string& path, const std::string& name);
void write_integer_attribute(hid_t file, const std::string& path, const std::string& name, std::int64_t value);
std::int64_t read_integer_attribute(hid_t file, const std::string& path, const std::string& name);

// "a scalar" or "12 x 3", for messages.
std::string describe_shape(const Shape& shape);

// "/" + name at the root, path + "/" + name below it.
std::string child_path(const std::string& path, const std::string& name);

} // namespace benderlab::dem::hdf5
