#include "io_text.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

namespace benderlab::signal::io::detail {

std::string_view trim(std::string_view s) noexcept {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && is_blank_char(s[b])) ++b;
  while (e > b && is_blank_char(s[e - 1])) --e;
  return s.substr(b, e - b);
}

bool is_blank(std::string_view s) noexcept { return trim(s).empty(); }

bool iequals(std::string_view a, std::string_view b) noexcept {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) {
      return (c >= 'A' && c <= 'Z') ? static_cast<char>(c + 32) : c;
    };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

std::string_view strip_utf8_bom(std::string_view text) noexcept {
  constexpr std::string_view bom = "\xEF\xBB\xBF";
  if (text.substr(0, bom.size()) == bom) text.remove_prefix(bom.size());
  return text;
}

bool is_valid_utf8(std::string_view text) noexcept {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  for (std::size_t i = 0; i < text.size();) {
    // Scope files are ASCII but for a unit or a name: 32 bytes at a time while no high bit is set.
    if (i + 32 <= text.size()) {
      std::uint64_t words[4];
      std::memcpy(words, text.data() + i, sizeof words);
      if (((words[0] | words[1] | words[2] | words[3]) & 0x8080808080808080ULL) == 0) {
        i += 32;
        continue;
      }
    }
    const unsigned char lead = byte(i);
    if (lead < 0x80) {
      ++i;
      continue;
    }
    // The sequence's length and the range of its second byte (RFC 3629, table 3-7 of Unicode).
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) length = 2;
    else if (lead == 0xE0) length = 3, low = 0xA0;
    else if (lead == 0xED) length = 3, high = 0x9F;
    else if (lead >= 0xE1 && lead <= 0xEF) length = 3;
    else if (lead == 0xF0) length = 4, low = 0x90;
    else if (lead == 0xF4) length = 4, high = 0x8F;
    else if (lead >= 0xF1 && lead <= 0xF3) length = 4;
    else return false;
    if (i + length > text.size() || byte(i + 1) < low || byte(i + 1) > high) return false;
    for (std::size_t k = 2; k < length; ++k)
      if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return false;
    i += length;
  }
  return true;
}

std::string latin1_to_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (const char c : text) {
    const auto b = static_cast<unsigned char>(c);
    if (b < 0x80) {
      out.push_back(c);
    } else {
      out.push_back(static_cast<char>(0xC0 | (b >> 6)));
      out.push_back(static_cast<char>(0x80 | (b & 0x3F)));
    }
  }
  return out;
}

namespace {

// UTF-16 (after its byte-order mark FF FE or FE FF) in UTF-8; a lone surrogate becomes U+FFFD.
std::string utf16_to_utf8(std::string_view bytes, bool little_endian) {
  const auto unit = [&](std::size_t i) {
    const auto a = static_cast<unsigned char>(bytes[i]), b = static_cast<unsigned char>(bytes[i + 1]);
    return little_endian ? static_cast<std::uint32_t>(a | (b << 8)) : static_cast<std::uint32_t>((a << 8) | b);
  };
  std::string out;
  out.reserve(bytes.size() / 2);
  for (std::size_t i = 0; i + 1 < bytes.size(); i += 2) {
    std::uint32_t c = unit(i);
    if (c >= 0xD800 && c <= 0xDBFF && i + 3 < bytes.size() && unit(i + 2) >= 0xDC00 && unit(i + 2) <= 0xDFFF) {
      c = 0x10000 + ((c - 0xD800) << 10) + (unit(i + 2) - 0xDC00);
      i += 2;
    } else if (c >= 0xD800 && c <= 0xDFFF) {
      c = 0xFFFD;
    }
    if (c < 0x80) {
      out.push_back(static_cast<char>(c));
    } else if (c < 0x800) {
      out.push_back(static_cast<char>(0xC0 | (c >> 6)));
      out.push_back(static_cast<char>(0x80 | (c & 0x3F)));
    } else if (c < 0x10000) {
      out.push_back(static_cast<char>(0xE0 | (c >> 12)));
      out.push_back(static_cast<char>(0x80 | ((c >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (c & 0x3F)));
    } else {
      out.push_back(static_cast<char>(0xF0 | (c >> 18)));
      out.push_back(static_cast<char>(0x80 | ((c >> 12) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | ((c >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (c & 0x3F)));
    }
  }
  return out;
}

} // namespace

std::string_view normalised_text(std::string_view text, std::string& storage) {
  // Windows tools write "Unicode" text as UTF-16 with a byte-order mark.
  if (text.size() >= 2 && (text.substr(0, 2) == "\xFF\xFE" || text.substr(0, 2) == "\xFE\xFF")) {
    storage = utf16_to_utf8(text.substr(2), text[0] == '\xFF');
    text = storage;
  }
  text = strip_utf8_bom(text);
  // The encoding is judged on the first 64 KiB (cut at a character's start): every layout's names
  // and units lie there, and a non-ASCII byte among the numbers below is refused as no number
  // anyway; checking a whole 100 MB file would cost a few % of its reading.
  std::size_t judged = std::min<std::size_t>(text.size(), 1 << 16);
  while (judged < text.size() && judged > 0 && (static_cast<unsigned char>(text[judged]) & 0xC0) == 0x80) --judged;
  if (!is_valid_utf8(text.substr(0, judged))) {
    storage = latin1_to_utf8(text);
    text = storage;
  }
  if (text.find('\n') == std::string_view::npos && text.find('\r') != std::string_view::npos) {
    storage = std::string(text);
    std::replace(storage.begin(), storage.end(), '\r', '\n');
    text = storage;
  }
  return text;
}

bool LineCursor::next(Line& line) noexcept {
  if (offset_ >= text_.size()) return false;
  const std::size_t newline = text_.find('\n', offset_);
  const std::size_t end = newline == std::string_view::npos ? text_.size() : newline;
  std::string_view content = text_.substr(offset_, end - offset_);
  if (!content.empty() && content.back() == '\r') content.remove_suffix(1);
  line = Line{content, number_, offset_};
  offset_ = newline == std::string_view::npos ? text_.size() : newline + 1;
  ++number_;
  return true;
}

std::vector<Cell> split_cells(std::string_view line, char delimiter) {
  std::vector<Cell> cells;
  const auto add = [&](std::size_t begin, std::size_t end) {
    std::size_t b = begin;
    std::size_t e = end;
    while (b < e && is_blank_char(line[b])) ++b;
    while (e > b && is_blank_char(line[e - 1])) --e;
    cells.push_back(Cell{line.substr(b, e - b), b + 1});
  };
  if (delimiter == blank_run) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && is_blank_char(line[i])) ++i;
      if (i == line.size()) break;
      const std::size_t begin = i;
      while (i < line.size() && !is_blank_char(line[i])) ++i;
      add(begin, i);
    }
    return cells;
  }
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = line.find(delimiter, begin);
    if (end == std::string_view::npos) {
      add(begin, line.size());
      return cells;
    }
    add(begin, end);
    begin = end + 1;
  }
}

namespace {

// The first few non-blank lines: enough to see header rows and a couple of data rows.
std::vector<std::string_view> sample_lines(std::string_view text, std::size_t offset,
                                           std::size_t wanted) {
  std::vector<std::string_view> lines;
  LineCursor cursor(text, offset);
  Line line;
  while (lines.size() < wanted && cursor.next(line))
    if (!is_blank(line.text)) lines.push_back(line.text);
  return lines;
}

} // namespace

char sniff_delimiter(std::string_view text) {
  const auto lines = sample_lines(text, 0, 8);
  if (lines.empty()) return ',';
  for (const char candidate : std::array{'\t', ';', ','}) {
    const bool on_every_line = std::all_of(lines.begin(), lines.end(), [&](std::string_view l) {
      return l.find(candidate) != std::string_view::npos;
    });
    if (on_every_line) return candidate;
  }
  const bool words_on_every_line = std::all_of(lines.begin(), lines.end(), [](std::string_view l) {
    return split_cells(l, blank_run).size() >= 2;
  });
  return words_on_every_line ? blank_run : ',';
}

char sniff_decimal_mark(std::string_view text, std::size_t data_offset, char delimiter) {
  if (delimiter == ',') return '.';
  bool comma = false;
  for (const std::string_view line : sample_lines(text, data_offset, 8))
    for (const Cell& cell : split_cells(line, delimiter)) {
      if (cell.text.find('.') != std::string_view::npos) return '.';
      comma = comma || cell.text.find(',') != std::string_view::npos;
    }
  return comma ? ',' : '.';
}

std::string quoted(std::string_view text) {
  std::size_t shown = std::min<std::size_t>(text.size(), 40);
  while (shown < text.size() && (static_cast<unsigned char>(text[shown]) & 0xC0) == 0x80) --shown; // whole characters
  std::string out(1, '\'');
  out.append(text.substr(0, shown));
  if (text.size() > shown) out.append("...");
  return out.append(1, '\'');
}

} // namespace benderlab::signal::io::detail
