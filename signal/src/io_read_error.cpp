#include "benderlab/signal/io/read_error.hpp"

namespace benderlab::signal::io {

namespace {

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
    : std::runtime_error(message(file, line, column, expected, found)), file_(std::move(file)),
      line_(line), column_(column), expected_(std::move(expected)), found_(std::move(found)) {}

ReadError::ReadError(std::string file, std::string expected, std::string found)
    : ReadError(std::move(file), 0, 0, std::move(expected), std::move(found)) {}

} // namespace benderlab::signal::io
