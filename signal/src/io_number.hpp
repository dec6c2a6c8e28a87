#pragma once
// Number parsing for scope files: std::from_chars (no locale, no allocation) plus what the
// instruments write around it: blanks, an explicit '+' (Keysight, Siglent), zero padding
// (Tektronix, handled by from_chars itself) and a decimal comma (PicoScope in European locales).
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <system_error>

namespace benderlab::signal::io::detail {

enum class NumberStatus {
  ok,
  empty,         // nothing but blanks
  not_a_number,  // text that is no number in the expected notation
  not_finite,    // nan, inf, an over-range mark, or beyond the double range
  decimal_comma, // "1,5" where the decimal mark is '.'
};

// Parses the whole of [begin, end) after trimming blanks; on return begin/end delimit the trimmed
// token (for messages). Inline because it runs once per cell.
inline NumberStatus parse_number(const char*& begin, const char*& end, char decimal_mark,
                                 double& value) noexcept {
  while (begin != end && (*begin == ' ' || *begin == '\t')) ++begin;
  while (end != begin && (end[-1] == ' ' || end[-1] == '\t')) --end;
  if (begin == end) return NumberStatus::empty;
  const char* first = begin;
  if (*first == '+') {
    ++first; // from_chars takes '-' but not '+'
    if (first == end || *first == '+' || *first == '-') return NumberStatus::not_a_number;
  }
  std::from_chars_result parsed{};
  if (decimal_mark == ',') {
    // Rare path: copy to a small buffer with the comma turned into the point from_chars wants.
    char buffer[64];
    const auto length = static_cast<std::size_t>(end - first);
    if (length > sizeof buffer) return NumberStatus::not_a_number;
    for (std::size_t i = 0; i < length; ++i) {
      if (first[i] == '.') return NumberStatus::not_a_number;
      buffer[i] = first[i] == ',' ? '.' : first[i];
    }
    parsed = std::from_chars(buffer, buffer + length, value);
    if (parsed.ec == std::errc::result_out_of_range) return NumberStatus::not_finite;
    if (parsed.ec != std::errc() || parsed.ptr != buffer + length)
      return NumberStatus::not_a_number;
  } else {
    parsed = std::from_chars(first, end, value);
    if (parsed.ec == std::errc::result_out_of_range) return NumberStatus::not_finite;
    if (parsed.ec != std::errc()) return NumberStatus::not_a_number;
    if (parsed.ptr != end)
      return *parsed.ptr == ',' ? NumberStatus::decimal_comma : NumberStatus::not_a_number;
  }
  return std::isfinite(value) ? NumberStatus::ok : NumberStatus::not_finite;
}

inline bool is_number(std::string_view text, char decimal_mark) noexcept {
  const char* b = text.data();
  const char* e = text.data() + text.size();
  double ignored = 0.0;
  return parse_number(b, e, decimal_mark, ignored) == NumberStatus::ok;
}

// The "expected ..." and "found ..." halves of the message for a cell that failed to parse.
// `what` names the cell, e.g. "field 3 (CH2)".
struct NumberProblem {
  std::string expected;
  std::string found;
};
NumberProblem describe_number_problem(NumberStatus status, std::string_view token,
                                      std::string_view what, char decimal_mark);

// "%.6g", for numbers quoted in messages.
std::string format_number(double value);

} // namespace benderlab::signal::io::detail
