#include "benderlab/dem/series_file.hpp"

#include "hdf5_atomic_file.hpp"
#include "hdf5_dataset.hpp"
#include "hdf5_handle.hpp"

#include <sstream>
#include <stdexcept>

namespace benderlab::dem {
namespace {

constexpr const char* series_format_name = "benderlab series";

void check_name(const NamedValues& v) {
  if (v.name.empty() || v.name.find_first_of("/\n") != std::string::npos)
    throw std::invalid_argument("series file: the name '" + v.name + "' is empty or holds '/' or a line break");
}

void write_group(hid_t file, const std::string& group, const std::vector<NamedValues>& entries, bool scalars) {
  hdf5::create_group(file, group);
  std::string names;
  for (const NamedValues& v : entries) {
    check_name(v);
    if (scalars && v.values.size() != 1)
      throw std::invalid_argument("series file: scalar '" + v.name + "' has " + std::to_string(v.values.size()) +
                                  " values, not 1");
    const hdf5::Shape shape = scalars ? hdf5::Shape{} : hdf5::Shape{v.values.size()};
    hdf5::write_dataset(file, hdf5::child_path(group, v.name), shape, v.values, v.unit);
    names += (names.empty() ? "" : "\n") + v.name;
  }
  hdf5::write_text_attribute(file, group, "names", names);
}

std::vector<NamedValues> read_group(hid_t file, const std::string& group) {
  std::vector<NamedValues> entries;
  std::istringstream names(hdf5::read_text_attribute(file, group, "names"));
  for (std::string name; std::getline(names, name);) {
    const std::string path = hdf5::child_path(group, name);
    NamedValues v{name, hdf5::read_text_attribute(file, path, "unit"), {}};
    hdf5::Shape shape;
    v.values = hdf5::read_dataset<double>(file, path, v.unit, shape);
    entries.push_back(std::move(v));
  }
  return entries;
}

} // namespace

void write_series_file(const std::filesystem::path& file, const SeriesFile& content) {
  for (const auto* group : {&content.series, &content.scalars})
    for (const NamedValues& v : *group) check_name(v);
  try {
    hdf5::write_file_atomically(file, [&](hid_t out) {
      hdf5::write_text_attribute(out, "/", "format", series_format_name);
      hdf5::write_integer_attribute(out, "/", "format_version", 1);
      hdf5::write_text_attribute(out, "/", "kind", content.kind);
      write_group(out, "/series", content.series, false);
      write_group(out, "/scalars", content.scalars, true);
    });
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write series file '" + file.string() + "': " + e.what());
  }
}

SeriesFile read_series_file(const std::filesystem::path& file) {
  const hdf5::QuietErrors quiet;
  try {
    const hdf5::Handle in = hdf5::open_file(file);
    if (hdf5::read_text_attribute(in.get(), "/", "format") != series_format_name)
      throw std::runtime_error("not a benderlab series file");
    SeriesFile content;
    content.kind = hdf5::read_text_attribute(in.get(), "/", "kind");
    content.series = read_group(in.get(), "/series");
    content.scalars = read_group(in.get(), "/scalars");
    return content;
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read series file '" + file.string() + "': " + e.what());
  }
}

} // namespace benderlab::dem
