#include "cli_checks.hpp"

#include <cmath>
#include <string>

namespace benderlab::cli {
namespace {

CLI::Validator number_check(bool allow_zero) {
  return CLI::Validator(
      [allow_zero](std::string& text) -> std::string {
        std::size_t used = 0;
        double v = 0.0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != text.size() || !std::isfinite(v) || v < 0.0 || (!allow_zero && v == 0.0))
          return "'" + text + "' must be a finite number " + (allow_zero ? ">= 0" : "> 0");
        return {};
      },
      allow_zero ? "NUMBER >= 0" : "NUMBER > 0");
}

} // namespace

const CLI::Validator positive_finite = number_check(false);
const CLI::Validator non_negative_finite = number_check(true);

} // namespace benderlab::cli
