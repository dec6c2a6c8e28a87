#include "cli_checks.hpp"

#include <cmath>
#include <optional>
#include <string>

#include <fmt/core.h>

namespace benderlab::cli {
namespace {

// The whole text as a finite number, or nothing.
std::optional<double> finite_number(const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

CLI::Validator number_check(bool allow_zero) {
  return CLI::Validator(
      [allow_zero](std::string& text) -> std::string {
        const std::optional<double> v = finite_number(text);
        if (!v || *v < 0.0 || (!allow_zero && *v == 0.0))
          return "'" + text + "' must be a finite number " + (allow_zero ? ">= 0" : "> 0");
        return {};
      },
      allow_zero ? "NUMBER >= 0" : "NUMBER > 0");
}

} // namespace

const CLI::Validator positive_finite = number_check(false);
const CLI::Validator non_negative_finite = number_check(true);

CLI::Validator plausible(PlausibleRange range) {
  const std::string description = fmt::format("NUMBER in [{:g}, {:g}]{}{}", range.low, range.high,
                                              *range.unit ? " " : "", range.unit);
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        const std::optional<double> v = finite_number(text);
        if (!v) return "'" + text + "' must be a finite number";
        if (*v >= range.low && *v <= range.high) return {};
        const std::string hint = *v < range.low ? range.hint_below : range.hint_above;
        const std::string unit = *range.unit ? std::string(" ") + range.unit : "";
        return fmt::format("{}{} lies outside the plausible [{:g}, {:g}]{}{}", text, unit, range.low, range.high, unit,
                           hint.empty() ? "" : " (" + hint + ")");
      },
      description);
}

} // namespace benderlab::cli
