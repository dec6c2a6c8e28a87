#pragma once
// What a caller may tell the scope readers instead of letting them guess from the content.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace benderlab::signal::io {

// Files above this size are refused before they are read: a bender-element shot is a few MB at
// most, so a bigger file is almost surely the wrong one, and reading it whole would take that much
// memory twice (text plus values).
inline constexpr std::uintmax_t default_max_file_bytes = std::uintmax_t{1} << 30; // 1 GiB

struct ReadOptions {
  // --- Every layout: unset means "guess from the content".
  std::optional<char> delimiter;          // ',', ';', '\t', or ' ' (runs of spaces and tabs)
  std::optional<char> decimal_mark;       // '.' or ','
  std::optional<std::string> vendor;      // force a layout: "tektronix", "tektronix-tds",
                                          // "tektronix-mso", "keysight", "rigol", "siglent",
                                          // "picoscope", "generic"
  std::vector<std::string> channel_names; // rename the channels, in file order (empty: keep)
  std::vector<std::string> channel_units; // replace the units, in file order (empty: keep)
  std::size_t min_channels = 1;           // fewer channels than this is a ReadError
  std::uintmax_t max_file_bytes = default_max_file_bytes;
  // More channels than this is a ReadError: a scope has a few, a virtual test's export one per
  // receiver slab; a row of a million cells would otherwise cost a thousand times its bytes in
  // per-channel bookkeeping.
  std::size_t max_channels = 4096;

  // --- Generic tables only. Setting any of these selects the generic layout; combining them with
  // a vendor other than "generic" is a std::invalid_argument.
  std::optional<bool> has_header;       // first row names the columns
  std::optional<int> time_column;       // 0-based field index of the time; -1: no time column
  std::optional<double> dt_s;           // sampling interval when there is no time column
  std::optional<std::string> time_unit; // unit of the time column ("s", "ms", "us", "ns")
};

} // namespace benderlab::signal::io
