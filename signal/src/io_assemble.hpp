#pragma once
// From columns read out of a file to a Trace: time base, names, units, checks.
#include "benderlab/signal/trace.hpp"
#include "io_layout.hpp"
#include "io_table.hpp"

namespace benderlab::signal::io::detail {

// Builds the trace and checks what only the whole table can show: at least one data row, the
// record length the header promised, times that increase uniformly (each step within 30 % of dt,
// each time within half a sample of t0 + i*dt, which admits the rounding of printed times but not
// a missing or doubled row), Rigol sample numbers that count up by one, and options.min_channels.
Trace assemble_trace(const Input& in, const Layout& layout, Columns columns);

} // namespace benderlab::signal::io::detail
