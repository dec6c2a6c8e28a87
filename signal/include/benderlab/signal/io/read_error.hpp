#pragma once
// The one exception the scope readers throw for a file that is not what it claims to be.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace benderlab::signal::io {

// what() reads "file:line:column: expected <expected>, found <found>", with line and column
// 1-based and the column counted in bytes from the start of the line (as compilers do), or
// "file: expected <expected>, found <found>" when the problem belongs to the whole file (its size,
// a channel file without its partner) rather than to one place in it. The file's text in
// <found> has its control bytes escaped as \xNN and is cut after 120 bytes.
class ReadError : public std::runtime_error {
public:
  ReadError(std::string file, std::size_t line, std::size_t column, std::string expected,
            std::string found);
  ReadError(std::string file, std::string expected, std::string found);

  const std::string& file() const noexcept { return file_; }
  std::size_t line() const noexcept { return line_; }     // 0 when the error has no position
  std::size_t column() const noexcept { return column_; } // 0 when the error has no position
  const std::string& expected() const noexcept { return expected_; }
  const std::string& found() const noexcept { return found_; }

private:
  std::string file_;
  std::size_t line_ = 0;
  std::size_t column_ = 0;
  std::string expected_;
  std::string found_;
};

} // namespace benderlab::signal::io
