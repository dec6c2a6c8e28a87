#pragma once
// Text primitives shared by the scope readers: lines, cells, trimming, delimiter and decimal-mark
// sniffing. Everything works on views into the file's text, so no cell is ever copied.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace benderlab::signal::io::detail {

// Delimiter value meaning "one or more spaces or tabs" (whitespace-separated columns).
inline constexpr char blank_run = ' ';

inline bool is_blank_char(char c) noexcept { return c == ' ' || c == '\t'; }
std::string_view trim(std::string_view s) noexcept;
bool is_blank(std::string_view s) noexcept;
bool iequals(std::string_view a, std::string_view b) noexcept;
std::string_view strip_utf8_bom(std::string_view text) noexcept;
// Whether the bytes are well-formed UTF-8 (no overlong forms, surrogates or code points above
// U+10FFFF).
bool is_valid_utf8(std::string_view text) noexcept;
// The bytes read as ISO-8859-1 (each byte its own code point), in UTF-8: a Windows or old scope
// export's "\xB5s" becomes "µs". Every result is valid UTF-8, whatever the bytes.
std::string latin1_to_utf8(std::string_view text);
// A file's text as every reader sees it: UTF-16 with a byte-order mark decoded, without a UTF-8
// byte-order mark, as Latin-1 when it is not UTF-8, and with lone CRs (classic Mac OS line ends, in a file without any LF) as LFs. The
// result views `text` or, when something had to change, `storage`.
std::string_view normalised_text(std::string_view text, std::string& storage);

// One physical line without its LF or CRLF. number is 1-based, offset is the byte offset of the
// line's first byte in the text.
struct Line {
  std::string_view text;
  std::size_t number = 0;
  std::size_t offset = 0;
};

class LineCursor {
public:
  explicit LineCursor(std::string_view text, std::size_t offset = 0, std::size_t number = 1)
      : text_(text), offset_(offset), number_(number) {}
  bool next(Line& line) noexcept;
  std::size_t offset() const noexcept { return offset_; } // where the next line starts

private:
  std::string_view text_;
  std::size_t offset_;
  std::size_t number_;
};

// A cell of a line, trimmed of spaces and tabs; column is the 1-based byte column of its first
// byte (for an empty cell: where its text would start).
struct Cell {
  std::string_view text;
  std::size_t column = 0;
};

std::vector<Cell> split_cells(std::string_view line, char delimiter);

// The 1-based column just past the end of a line, for "found the end of the line" messages.
inline std::size_t end_column(std::string_view line) noexcept { return line.size() + 1; }

// The first of tab, ';' and ',' that occurs on every one of the first few non-blank lines, else
// blank_run when those lines all hold at least two blank-separated words, else ','.
char sniff_delimiter(std::string_view text);

// ',' when the first data rows of a table not separated by commas write numbers with a decimal
// comma and no decimal point, else '.'.
char sniff_decimal_mark(std::string_view text, std::size_t data_offset, char delimiter);

// "'text'" cut after 40 bytes of whole UTF-8 characters, for the "found ..." part of messages
// (ReadError escapes the control bytes).
std::string quoted(std::string_view text);

} // namespace benderlab::signal::io::detail
