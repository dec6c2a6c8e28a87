// Entry points of the scope readers: load, recognise the layout, read header and data, assemble.
#include "benderlab/signal/io/scope_reader.hpp"

#include "io_assemble.hpp"
#include "io_layout.hpp"
#include "io_table.hpp"
#include "io_text.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <system_error>

namespace benderlab::signal::io {

namespace {

using detail::LayoutKind;

// "1610612736 bytes (1.50 GiB)": the exact count, and a size a person can take in.
std::string byte_size(std::uintmax_t bytes) {
  const std::string exact = std::to_string(bytes) + " bytes";
  const auto amount = static_cast<double>(bytes);
  char readable[32];
  if (bytes >= (1ULL << 30))
    std::snprintf(readable, sizeof readable, " (%.2f GiB)",
                  amount / static_cast<double>(1ULL << 30));
  else if (bytes >= (1ULL << 20))
    std::snprintf(readable, sizeof readable, " (%.2f MiB)",
                  amount / static_cast<double>(1ULL << 20));
  else
    return exact;
  return exact + readable;
}

void check_size(const std::string& file, std::uintmax_t bytes, std::uintmax_t limit) {
  if (bytes > limit)
    throw ReadError(file,
                    "a file of at most " + byte_size(limit) + " (ReadOptions::max_file_bytes)",
                    byte_size(bytes));
}

void check_options(const ReadOptions& options) {
  if (options.delimiter && *options.delimiter != ',' && *options.delimiter != ';' &&
      *options.delimiter != '\t' && *options.delimiter != detail::blank_run)
    throw std::invalid_argument("read options: delimiter must be ',', ';', tab or ' '");
  if (options.decimal_mark && *options.decimal_mark != '.' && *options.decimal_mark != ',')
    throw std::invalid_argument("read options: decimal_mark must be '.' or ','");
  if (options.delimiter && options.decimal_mark && *options.delimiter == *options.decimal_mark)
    throw std::invalid_argument("read options: delimiter and decimal_mark must differ");
}

LayoutKind named_layout(const std::string& vendor, const detail::Head& head) {
  using detail::iequals;
  if (iequals(vendor, "tektronix")) // both Tektronix layouts are told apart by content
    return detail::detect_layout_kind(head) == LayoutKind::tektronix_mso
               ? LayoutKind::tektronix_mso
               : LayoutKind::tektronix_tds;
  if (iequals(vendor, "agilent")) return LayoutKind::keysight;
  for (const LayoutKind kind :
       {LayoutKind::tektronix_tds, LayoutKind::tektronix_mso, LayoutKind::keysight,
        LayoutKind::rigol, LayoutKind::siglent, LayoutKind::picoscope, LayoutKind::generic})
    if (iequals(vendor, detail::layout_name(kind)) || iequals(vendor, detail::vendor_name(kind)))
      return kind;
  throw std::invalid_argument("read options: unknown vendor '" + vendor +
                              "' (tektronix, tektronix-tds, tektronix-mso, keysight, rigol, "
                              "siglent, picoscope, generic)");
}

LayoutKind choose_layout(const ReadOptions& options, const detail::Head& head) {
  const bool generic_options =
      options.has_header || options.time_column || options.dt_s || options.time_unit;
  if (!options.vendor)
    return generic_options ? LayoutKind::generic : detail::detect_layout_kind(head);
  const LayoutKind kind = named_layout(*options.vendor, head);
  if (generic_options && kind != LayoutKind::generic)
    throw std::invalid_argument("read options: has_header, time_column, dt_s and time_unit "
                                "describe a generic table, not vendor '" +
                                *options.vendor + "'");
  return kind;
}

detail::Layout parse_header(LayoutKind kind, const detail::Input& in) {
  switch (kind) {
  case LayoutKind::tektronix_tds: return detail::parse_tektronix_tds(in);
  case LayoutKind::tektronix_mso: return detail::parse_tektronix_mso(in);
  case LayoutKind::keysight: return detail::parse_keysight(in);
  case LayoutKind::rigol: return detail::parse_rigol(in);
  case LayoutKind::siglent: return detail::parse_siglent(in);
  case LayoutKind::picoscope: return detail::parse_picoscope(in);
  case LayoutKind::generic: break;
  }
  return detail::parse_generic(in);
}

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};

} // namespace

Trace read_scope_text(std::string_view text, const std::string& source_name,
                      const ReadOptions& options) {
  check_size(source_name, text.size(), options.max_file_bytes);
  check_options(options);
  std::string storage;
  text = detail::normalised_text(text, storage);
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
    throw ReadError(source_name, 1, 1, "a scope header or data", "an empty file");

  const char delimiter = options.delimiter.value_or(detail::sniff_delimiter(text));
  const detail::Input in{text, source_name, delimiter, detail::read_head(text, delimiter), options};
  const detail::Layout layout = parse_header(choose_layout(options, in.head), in);
  if (layout.channels.size() > options.max_channels)
    throw ReadError(source_name, layout.channels_line, 1, "at most " + std::to_string(options.max_channels) + " channels",
                    std::to_string(layout.channels.size()));
  const char decimal_mark = options.decimal_mark.value_or(
      detail::sniff_decimal_mark(text, layout.data_offset, delimiter));
  return detail::assemble_trace(in, layout, detail::read_columns(in, layout, decimal_mark));
}

Trace read_scope_file(const std::filesystem::path& file, const ReadOptions& options) {
  const std::string name = file.string();
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  if (error) throw ReadError(name, "a readable file", error.message());
  check_size(name, size, options.max_file_bytes);

  const std::unique_ptr<std::FILE, FileCloser> stream(std::fopen(name.c_str(), "rb"));
  if (!stream) throw ReadError(name, "a readable file", std::strerror(errno));
  std::string text(static_cast<std::size_t>(size), '\0');
  const std::size_t got = std::fread(text.data(), 1, text.size(), stream.get());
  if (got != text.size() && std::ferror(stream.get()))
    throw ReadError(name, "a readable file",
                    "a read error after " + std::to_string(got) + " bytes");
  text.resize(got);
  return read_scope_text(text, name, options);
}

} // namespace benderlab::signal::io
