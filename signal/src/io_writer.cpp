// write_trace_csv: a plain table the generic reader reads back exactly.
#include "benderlab/signal/io/trace_csv_writer.hpp"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>

namespace benderlab::signal::io {

namespace fs = std::filesystem;

namespace {

void check_cell_text(std::string_view text, const char* what) {
  if (text.find_first_of(",[]\r\n") != std::string_view::npos)
    throw std::invalid_argument("write_trace_csv: " + std::string(what) + " '" + std::string(text) +
                                "' holds ',', '[', ']' or a line break, which a CSV cell cannot");
}

std::string header(const Trace& trace) {
  std::string line = "time_s";
  for (const Channel& c : trace.channels()) {
    check_cell_text(c.name, "channel name");
    check_cell_text(c.unit, "unit");
    line += "," + c.name;
    if (!c.unit.empty()) line += " [" + c.unit + "]";
  }
  return line + "\n";
}

// Appends the shortest text that reads back to the same double.
void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};

[[noreturn]] void fail(const fs::path& temporary, const fs::path& out, const std::string& what) {
  std::error_code ignored;
  fs::remove(temporary, ignored);
  throw std::runtime_error("write_trace_csv: cannot write " + out.string() + ": " + what);
}

} // namespace

void write_trace_csv(const Trace& trace, const fs::path& out) {
  const std::string head = header(trace);
  fs::path temporary = out;
  temporary += ".partial";
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(temporary.string().c_str(), "wb"));
  if (!file) fail(temporary, out, std::strerror(errno));

  std::string chunk = head;
  constexpr std::size_t flush_at = 1 << 16;
  const auto flush = [&] {
    if (std::fwrite(chunk.data(), 1, chunk.size(), file.get()) != chunk.size())
      fail(temporary, out, std::strerror(errno));
    chunk.clear();
  };
  for (std::size_t i = 0; i < trace.size(); ++i) {
    append_number(chunk, trace.time(i));
    for (const Channel& c : trace.channels()) {
      chunk += ',';
      append_number(chunk, c.values[i]);
    }
    chunk += '\n';
    if (chunk.size() >= flush_at) flush();
  }
  flush();
  if (std::fclose(file.release()) != 0) fail(temporary, out, std::strerror(errno));
  std::error_code error;
  fs::rename(temporary, out, error);
  if (error) fail(temporary, out, error.message());
}

} // namespace benderlab::signal::io
