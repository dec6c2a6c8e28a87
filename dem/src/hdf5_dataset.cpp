#include "hdf5_dataset.hpp"

#include <algorithm>
#include <cstring>
#include <functional>
#include <numeric>
#include <stdexcept>

namespace benderlab::dem::hdf5 {
namespace {

// HDF5 type of each element type: in memory (native) and in the file (fixed little-endian, so a
// file reads the same on any machine).
template <typename T> struct Element;
template <> struct Element<double> {
  static hid_t memory() { return H5T_NATIVE_DOUBLE; }
  static hid_t stored() { return H5T_IEEE_F64LE; }
  static constexpr const char* name = "64-bit float";
};
template <> struct Element<std::int8_t> {
  static hid_t memory() { return H5T_NATIVE_INT8; }
  static hid_t stored() { return H5T_STD_I8LE; }
  static constexpr const char* name = "8-bit signed integer";
};
template <> struct Element<std::uint8_t> {
  static hid_t memory() { return H5T_NATIVE_UINT8; }
  static hid_t stored() { return H5T_STD_U8LE; }
  static constexpr const char* name = "8-bit unsigned integer";
};
template <> struct Element<std::int32_t> {
  static hid_t memory() { return H5T_NATIVE_INT32; }
  static hid_t stored() { return H5T_STD_I32LE; }
  static constexpr const char* name = "32-bit signed integer";
};
template <> struct Element<std::uint32_t> {
  static hid_t memory() { return H5T_NATIVE_UINT32; }
  static hid_t stored() { return H5T_STD_U32LE; }
  static constexpr const char* name = "32-bit unsigned integer";
};
template <> struct Element<std::uint64_t> {
  static hid_t memory() { return H5T_NATIVE_UINT64; }
  static hid_t stored() { return H5T_STD_U64LE; }
  static constexpr const char* name = "64-bit unsigned integer";
};

std::string quoted(const std::string& path) { return "'" + path + "'"; }
std::string dataset(const std::string& path) { return "dataset " + quoted(path); }
std::string attribute(const std::string& path, const std::string& name) {
  return "attribute " + quoted(name) + " of " + quoted(path);
}

[[noreturn]] void refuse(const std::string& what) { throw std::runtime_error(what); }

std::string describe_type(hid_t type) {
  const std::size_t bits = 8 * H5Tget_size(type);
  switch (H5Tget_class(type)) {
  case H5T_INTEGER:
    return std::to_string(bits) + "-bit " + (H5Tget_sign(type) == H5T_SGN_NONE ? "unsigned" : "signed") + " integer";
  case H5T_FLOAT: return std::to_string(bits) + "-bit float";
  case H5T_STRING: return "string";
  default: return "a compound or other non-numeric type";
  }
}

hsize_t element_count(const Shape& shape) {
  return std::accumulate(shape.begin(), shape.end(), hsize_t{1}, std::multiplies<>());
}

Handle dataspace_of(const Shape& shape, const std::string& what) {
  if (shape.empty()) return {H5Screate(H5S_SCALAR), H5Sclose, what};
  return {H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), H5Sclose, what};
}

Shape shape_of(hid_t space, const std::string& what) {
  const H5S_class_t kind = H5Sget_simple_extent_type(space);
  if (kind == H5S_SCALAR) return {};
  if (kind != H5S_SIMPLE) refuse(what + ": holds no values (null dataspace)");
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) fail(what + ": cannot read its shape");
  Shape shape(static_cast<std::size_t>(rank));
  if (H5Sget_simple_extent_dims(space, shape.data(), nullptr) < 0) fail(what + ": cannot read its shape");
  return shape;
}

// Fixed-length, zero-padded UTF-8 text of at least one byte (HDF5 refuses size 0).
Handle text_type(std::size_t length, const std::string& what) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, what);
  check(H5Tset_size(type.get(), std::max<std::size_t>(length, 1)), what);
  check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), what);
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), what);
  return type;
}

Handle open_attribute(hid_t file, const std::string& path, const std::string& name) {
  const std::string what = attribute(path, name);
  if (!exists(file, path)) refuse(what + " is missing (" + quoted(path) + " does not exist)");
  const htri_t found = H5Aexists_by_name(file, path.c_str(), name.c_str(), H5P_DEFAULT);
  if (found < 0) fail("cannot look up " + what);
  if (found == 0) refuse(what + " is missing");
  return {H5Aopen_by_name(file, path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
          "cannot open " + what};
}

// File locking where the file system offers it, and no failure where it does not (some cluster
// file systems have no locks; HDF5 would otherwise refuse every file there).
Handle file_access(const std::string& what) {
  Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, what);
  check(H5Pset_file_locking(access.get(), true, true), what);
  return access;
}

} // namespace

std::string describe_shape(const Shape& shape) {
  if (shape.empty()) return "a scalar";
  std::string text;
  for (hsize_t extent : shape) text += (text.empty() ? "" : " x ") + std::to_string(extent);
  return text;
}

std::string child_path(const std::string& path, const std::string& name) {
  return path == "/" ? "/" + name : path + "/" + name;
}

Handle create_file(const std::filesystem::path& file) {
  const std::string what = "cannot create the HDF5 file";
  const Handle access = file_access(what);
  return {H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose, what};
}

Handle open_file(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::exists(file, error)) refuse("the file does not exist");
  if (!std::filesystem::is_regular_file(file, error)) refuse("not a regular file");
  const htri_t is_hdf5 = H5Fis_hdf5(file.c_str());
  if (is_hdf5 < 0) fail("cannot read the file");
  if (is_hdf5 == 0) refuse("not an HDF5 file (no HDF5 signature)");
  const std::string what = "cannot open the HDF5 file";
  const Handle access = file_access(what);
  return {H5Fopen(file.c_str(), H5F_ACC_RDONLY, access.get()), H5Fclose, what};
}

void create_group(hid_t file, const std::string& path) {
  Handle group(H5Gcreate2(file, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
               "cannot create group " + quoted(path));
  group.close("cannot create group " + quoted(path));
}

bool exists(hid_t file, const std::string& path) {
  // H5Lexists fails, rather than answering no, when a group on the way is missing: test each prefix.
  for (std::size_t end = path.find('/', 1);; end = path.find('/', end + 1)) {
    const std::string prefix = path.substr(0, end);
    if (prefix != "/" && H5Lexists(file, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (end == std::string::npos) return true;
  }
}

template <typename T>
void write_dataset(hid_t file, const std::string& path, const Shape& shape, const std::vector<T>& values,
                   const std::string& unit) {
  const std::string what = "cannot write " + dataset(path);
  if (element_count(shape) != values.size()) {
    refuse(what + ": " + std::to_string(values.size()) + " values do not fill " + describe_shape(shape));
  }
  const Handle space = dataspace_of(shape, what);
  Handle data(H5Dcreate2(file, path.c_str(), Element<T>::stored(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT),
              H5Dclose, what);
  // An empty vector may have no storage; HDF5 wants a buffer only when there is something to write.
  if (!values.empty()) {
    check(H5Dwrite(data.get(), Element<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), what);
  }
  data.close(what);
  write_text_attribute(file, path, "unit", unit);
}

template <typename T>
std::vector<T> read_dataset(hid_t file, const std::string& path, const std::string& unit, Shape& shape) {
  const std::string what = dataset(path);
  if (!exists(file, path)) refuse(what + " is missing");
  const Handle data(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, "cannot open " + what);
  const Handle type(H5Dget_type(data.get()), H5Tclose, "cannot read the type of " + what);
  if (H5Tequal(type.get(), Element<T>::stored()) <= 0) {
    refuse(what + ": stored as " + describe_type(type.get()) + ", expected " + Element<T>::name);
  }
  const std::string stored_unit = read_text_attribute(file, path, "unit");
  if (stored_unit != unit) refuse(what + ": unit '" + stored_unit + "', expected '" + unit + "'");
  const Handle space(H5Dget_space(data.get()), H5Sclose, "cannot read the shape of " + what);
  shape = shape_of(space.get(), what);
  std::vector<T> values(element_count(shape));
  if (!values.empty()) {
    check(H5Dread(data.get(), Element<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          "cannot read " + what);
  }
  return values;
}

void write_text_attribute(hid_t file, const std::string& path, const std::string& name, const std::string& value) {
  const std::string what = "cannot write " + attribute(path, name);
  const Handle type = text_type(value.size(), what);
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose, what);
  Handle stored(H5Acreate_by_name(file, path.c_str(), name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                  H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose, what);
  std::string padded = value;
  padded.resize(H5Tget_size(type.get()), '\0');
  check(H5Awrite(stored.get(), type.get(), padded.data()), what);
  stored.close(what);
}

std::string read_text_attribute(hid_t file, const std::string& path, const std::string& name) {
  const std::string what = attribute(path, name);
  const Handle stored = open_attribute(file, path, name);
  const Handle type(H5Aget_type(stored.get()), H5Tclose, "cannot read the type of " + what);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) != 0) {
    refuse(what + ": stored as " + describe_type(type.get()) + ", expected fixed-length text");
  }
  std::string text(H5Tget_size(type.get()), '\0');
  check(H5Aread(stored.get(), type.get(), text.data()), "cannot read " + what);
  // Zero-padded or zero-terminated: the text ends at the first zero byte.
  text.resize(std::strlen(text.c_str()));
  return text;
}

void write_integer_attribute(hid_t file, const std::string& path, const std::string& name, std::int64_t value) {
  const std::string what = "cannot write " + attribute(path, name);
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose, what);
  Handle stored(H5Acreate_by_name(file, path.c_str(), name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT,
                                  H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose, what);
  check(H5Awrite(stored.get(), H5T_NATIVE_INT64, &value), what);
  stored.close(what);
}

std::int64_t read_integer_attribute(hid_t file, const std::string& path, const std::string& name) {
  const std::string what = attribute(path, name);
  const Handle stored = open_attribute(file, path, name);
  const Handle type(H5Aget_type(stored.get()), H5Tclose, "cannot read the type of " + what);
  if (H5Tget_class(type.get()) != H5T_INTEGER) {
    refuse(what + ": stored as " + describe_type(type.get()) + ", expected an integer");
  }
  std::int64_t value = 0;
  check(H5Aread(stored.get(), H5T_NATIVE_INT64, &value), "cannot read " + what);
  return value;
}

#define BENDERLAB_HDF5_ELEMENT(T)                                                                             \
  template void write_dataset<T>(hid_t, const std::string&, const Shape&, const std::vector<T>&,             \
                                 const std::string&);                                                        \
  template std::vector<T> read_dataset<T>(hid_t, const std::string&, const std::string&, Shape&);
BENDERLAB_HDF5_ELEMENT(double)
BENDERLAB_HDF5_ELEMENT(std::int8_t)
BENDERLAB_HDF5_ELEMENT(std::uint8_t)
BENDERLAB_HDF5_ELEMENT(std::int32_t)
BENDERLAB_HDF5_ELEMENT(std::uint32_t)
BENDERLAB_HDF5_ELEMENT(std::uint64_t)
#undef BENDERLAB_HDF5_ELEMENT

} // namespace benderlab::dem::hdf5
