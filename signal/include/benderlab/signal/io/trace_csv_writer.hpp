#pragma once
// Writes a Trace as a plain CSV table that read_scope_file reads back to the same trace.
#include "benderlab/signal/trace.hpp"

#include <filesystem>

namespace benderlab::signal::io {

// Header "time_s,NAME [UNIT],..." then one row per sample; every number is written with the
// shortest digits that read back to the same double, so values and t0 round-trip exactly (dt is
// re-derived from the times, to within a few units in the last place). The file is written under a
// temporary name in the same folder and renamed at the end, so a failure never leaves half a
// file. Throws std::invalid_argument for a name or unit that a CSV cell cannot hold (',', '[',
// ']', line breaks) and std::runtime_error when the file cannot be written.
void write_trace_csv(const Trace& trace, const std::filesystem::path& out);

} // namespace benderlab::signal::io
