#include "benderlab/signal/io/read_error.hpp"

namespace benderlab::signal::io {

namespace {

// File text as a message may show it: control bytes escaped (an ESC in a cell must not reach the
// terminal) and at most max_shown bytes, cut between UTF-8 sequences.
std::string printable(const std::string& text) {
  constexpr std::size_t max_shown = 120;
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= max_shown && (static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      return out.append("... (").append(std::to_string(text.size())).append(" bytes)");
    }
    const auto b = static_cast<unsigned char>(text[i]);
    if (b < 0x20 || b == 0x7F) {
      constexpr char hex[] = "0123456789ABCDEF";
      out.append("\\x").push_back(hex[b >> 4]);
      out.push_back(hex[b & 0xF]);
    } else {
      out.push_back(text[i]);
    }
  }
  return out;
}

std::string message(const std::string& file, std::size_t line, std::size_t column,
                    const std::string& expected, const std::string& found) {
  // Appended piece by piece: gcc 12 warns falsely (-Wrestrict) on ":" + std::to_string(...).
  std::string text = file;
  if (line != 0) {
    text.append(":").append(std::to_string(line));
    text.append(":").append(std::to_string(column));
  }
  return text.append(": expected ").append(expected).append(", found ").append(found);
}

} // namespace

ReadError::ReadError(std::string file, std::size_t line, std::size_t column, std::string expected,
                     std::string found)
    : std::runtime_error(message(file, line, column, expected, printable(found))), file_(std::move(file)),
      line_(line), column_(column), expected_(std::move(expected)), found_(printable(found)) {}

ReadError::ReadError(std::string file, std::string expected, std::string found)
    : ReadError(std::move(file), 0, 0, std::move(expected), std::move(found)) {}

} // namespace benderlab::signal::io
