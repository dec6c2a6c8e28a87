#pragma once
// Number parsing for scope files: std::from_chars (no locale, no allocation) plus what the
// instruments write around it: blanks, an explicit '+' (Keysight, Siglent), zero padding
// (Tektronix, handled by from_chars itself) and a decimal comma (PicoScope in European locales).
#include <bit>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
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

// Exact decimal parsing for the numbers 8- to 12-bit scopes write ("2.76e-01", "-00.018940000000"):
// when the digits form an integer m <= 2^53 and the decimal exponent e has |e| <= 22, both m and
// 10^|e| are exact doubles, so the one multiplication or division m * 10^e is correctly rounded:
// the same double from_chars returns (Clinger's fast path), at a fraction of its cost.
// Reads [+-]digits[.digits][(e|E)[+-]digits] from p on and returns where that stops, or nullptr,
// leaving value alone, when the text there is not such a number or has too many digits or too
// large an exponent: from_chars then decides.
// Unbounded (Bounded false) leaves out the end checks, a tenth of the work of reading a data row:
// the caller guarantees that the text from p on reaches a character no number holds (a line's
// '\n' or '\r') before `end`, so every scan stops there anyway.
template <bool Bounded = true>
inline const char* parse_short_decimal(const char* p, const char* const end,
                                       double& value) noexcept {
  static constexpr double powers_of_ten[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                             1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                             1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  constexpr int max_digits = 19; // any 19-digit integer fits in 64 bits
  constexpr int max_power = 22;
  // The character at q; '\0', which no number holds, at the end.
  const auto at = [end](const char* q) { return Bounded && q == end ? '\0' : *q; };
  const auto is_digit = [](char c) { return c >= '0' && c <= '9'; };
  // Signs are taken without a branch: they vary from sample to sample, so a branch would be
  // mispredicted half of the time.
  const bool negative = at(p) == '-';
  p += at(p) == '-' || at(p) == '+';
  std::uint64_t mantissa = 0;
  int digits = 0, exponent = 0;
  for (; is_digit(at(p)); ++p, ++digits)
    mantissa = 10 * mantissa + static_cast<unsigned>(*p - '0');
  if (at(p) == '.')
    for (++p; is_digit(at(p)); ++p, ++digits, --exponent)
      mantissa = 10 * mantissa + static_cast<unsigned>(*p - '0');
  if (digits == 0 || digits > max_digits || mantissa > (std::uint64_t{1} << 53)) return nullptr;
  if (at(p) == 'e' || at(p) == 'E') {
    ++p;
    const bool negative_exponent = at(p) == '-';
    p += at(p) == '-' || at(p) == '+';
    int written = 0, exponent_digits = 0;
    for (; is_digit(at(p)) && exponent_digits < 4; ++p, ++exponent_digits)
      written = 10 * written + (*p - '0');
    if (exponent_digits == 0 || is_digit(at(p))) return nullptr;
    exponent += negative_exponent ? -written : written;
  }
  if (exponent < -max_power || exponent > max_power) return nullptr;
  const auto m = static_cast<double>(mantissa);
  const double magnitude =
      exponent < 0 ? m / powers_of_ten[-exponent] : m * powers_of_ten[exponent];
  // The sign bit is set by hand: `negative ? -magnitude : magnitude` compiles to a branch here.
  value = std::bit_cast<double>(std::bit_cast<std::uint64_t>(magnitude) |
                                std::uint64_t{negative} << 63);
  return p;
}

// Narrows [begin, end) to the text between leading and trailing blanks.
inline void trim_blanks(const char*& begin, const char*& end) noexcept {
  while (begin != end && (*begin == ' ' || *begin == '\t')) ++begin;
  while (end != begin && (end[-1] == ' ' || end[-1] == '\t')) --end;
}

// Parses the whole of the trimmed, non-empty token [begin, end) with from_chars, which knows every
// notation and every digit count, and tells what is wrong with a token that is no number.
inline NumberStatus parse_any_number(const char* begin, const char* end, char decimal_mark,
                                     double& value) noexcept {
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

// Parses the whole of [begin, end) after trimming blanks; on return begin/end delimit the trimmed
// token (for messages). Inline because it runs once per cell.
inline NumberStatus parse_number(const char*& begin, const char*& end, char decimal_mark,
                                 double& value) noexcept {
  trim_blanks(begin, end);
  if (begin == end) return NumberStatus::empty;
  if (decimal_mark == '.' && parse_short_decimal(begin, end, value) == end) return NumberStatus::ok;
  return parse_any_number(begin, end, decimal_mark, value);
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
