#include "io_number.hpp"

#include "io_text.hpp"

#include <cstdio>

namespace benderlab::signal::io::detail {

NumberProblem describe_number_problem(NumberStatus status, std::string_view token,
                                      std::string_view what, char decimal_mark) {
  const std::string mark = decimal_mark == ',' ? "','" : "'.'";
  const std::string cell(what);
  if (status == NumberStatus::empty) return {"a number in " + cell, "an empty cell"};
  // PicoScope writes an infinity sign for a sample beyond the input range.
  if (token.find("\xE2\x88\x9E") != std::string_view::npos)
    return {"a finite number in " + cell, quoted(token) + " (an over-range sample)"};
  switch (status) {
  case NumberStatus::not_finite: return {"a finite number in " + cell, quoted(token)};
  case NumberStatus::decimal_comma:
    return {"a number with " + mark + " as decimal mark in " + cell,
            quoted(token) + " (a decimal comma: set decimal_mark to ',')"};
  case NumberStatus::empty:
  case NumberStatus::not_a_number:
  case NumberStatus::ok: break;
  }
  return {"a number with " + mark + " as decimal mark in " + cell, quoted(token)};
}

std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

} // namespace benderlab::signal::io::detail
