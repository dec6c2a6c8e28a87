#include "io_units.hpp"

#include "io_text.hpp"

#include <utility>

namespace benderlab::signal::io::detail {

namespace {

std::string_view strip_brackets(std::string_view s) noexcept {
  s = trim(s);
  if (s.size() >= 2 &&
      ((s.front() == '(' && s.back() == ')') || (s.front() == '[' && s.back() == ']')))
    s = trim(s.substr(1, s.size() - 2));
  return s;
}

// Splits a micro sign written as u, µ (U+00B5) or μ (U+03BC) off the front.
bool strip_micro(std::string_view& s) noexcept {
  for (const std::string_view micro :
       {std::string_view("u"), std::string_view("\xC2\xB5"), std::string_view("\xCE\xBC")})
    if (s.size() > micro.size() && s.substr(0, micro.size()) == micro) {
      s.remove_prefix(micro.size());
      return true;
    }
  return false;
}

std::optional<std::string> base_symbol(std::string_view s) {
  if (s.size() != 1) return std::nullopt;
  switch (s[0]) {
  case 'V':
  case 'v': return "V";
  case 'A':
  case 'a': return "A";
  case 'W':
  case 'w': return "W";
  case 'S':
  case 's': return "s";
  default: return std::nullopt;
  }
}

} // namespace

std::optional<std::string> known_unit(std::string_view written) {
  const std::string_view s = strip_brackets(written);
  static constexpr std::pair<std::string_view, std::string_view> words[] = {
      {"volt", "V"},       {"volts", "V"},       {"millivolt", "mV"},   {"millivolts", "mV"},
      {"microvolt", "uV"}, {"microvolts", "uV"}, {"ampere", "A"},       {"amperes", "A"},
      {"amp", "A"},        {"amps", "A"},        {"milliampere", "mA"}, {"watt", "W"},
      {"watts", "W"},      {"second", "s"},      {"seconds", "s"},      {"sec", "s"}};
  for (const auto& [word, symbol] : words)
    if (iequals(s, word)) return std::string(symbol);
  if (auto base = base_symbol(s)) return base;
  std::string_view rest = s;
  if (strip_micro(rest)) {
    if (auto base = base_symbol(rest)) return "u" + *base;
    return std::nullopt;
  }
  if (s.size() == 2 && (s[0] == 'k' || s[0] == 'm' || s[0] == 'n' || s[0] == 'p'))
    if (auto base = base_symbol(s.substr(1))) return std::string(1, s[0]) + *base;
  return std::nullopt;
}

std::string normalise_unit(std::string_view written) {
  if (auto unit = known_unit(written)) return *unit;
  return std::string(strip_brackets(written));
}

std::optional<double> seconds_per_unit(std::string_view written) {
  const std::string_view s = strip_brackets(written);
  static constexpr std::pair<std::string_view, double> units[] = {
      {"s", 1.0},   {"sec", 1.0}, {"second", 1.0}, {"seconds", 1.0},
      {"ms", 1e-3}, {"us", 1e-6}, {"ns", 1e-9},    {"ps", 1e-12}};
  for (const auto& [unit, seconds] : units)
    if (iequals(s, unit)) return seconds;
  std::string_view rest = s;
  if (strip_micro(rest) && iequals(rest, "s")) return 1e-6; // µs, μs
  return std::nullopt;
}

NameAndUnit split_name_and_unit(std::string_view header_cell) noexcept {
  const std::string_view cell = trim(header_cell);
  if (cell.size() >= 2 && (cell.back() == ']' || cell.back() == ')')) {
    const char open = cell.back() == ']' ? '[' : '(';
    const std::size_t at = cell.rfind(open);
    if (at != std::string_view::npos && at > 0)
      return {trim(cell.substr(0, at)), trim(cell.substr(at + 1, cell.size() - at - 2))};
  }
  return {cell, {}};
}

} // namespace benderlab::signal::io::detail
