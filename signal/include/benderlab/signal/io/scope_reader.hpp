#pragma once
// Readers for oscilloscope CSV exports (Tektronix, Keysight/Agilent, Rigol, Siglent, PicoScope)
// and plain CSV/TSV tables. The layout is recognised from the content, never from fixed line
// counts; docs/scope-formats.md describes each layout and the rules used.
//
// Every reader returns a Trace whose time base is in seconds, whose channels keep the names the
// file gives them and their values in the file's own units (unit spelling normalised: "Volt" ->
// "V"), and whose SourceInfo names the file, the vendor, and the model and trigger time where the
// file states them. Bad input is a ReadError naming file, line and column.
#include "benderlab/signal/io/read_error.hpp"
#include "benderlab/signal/io/read_options.hpp"
#include "benderlab/signal/trace.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace benderlab::signal::io {

// Reads one file in one go. Refuses files larger than options.max_file_bytes.
Trace read_scope_file(const std::filesystem::path& file, const ReadOptions& options = {});

// Same as read_scope_file for text already in memory; source_name is used in messages and as
// SourceInfo::file.
Trace read_scope_text(std::string_view text, const std::string& source_name,
                      const ReadOptions& options = {});

// The layout the detector recognises in the text: "tektronix-tds", "tektronix-mso",
// "keysight-infiniivision", "rigol", "siglent", "picoscope" or "generic".
std::string detect_layout(std::string_view text);

} // namespace benderlab::signal::io
