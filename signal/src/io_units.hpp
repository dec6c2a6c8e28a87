#pragma once
// Unit spelling in scope files ("Volt", "(mV)", "S", "second") mapped to one spelling.
#include <optional>
#include <string>
#include <string_view>

namespace benderlab::signal::io::detail {

// The normalised spelling of a unit the readers know (V, A, W and s with the prefixes k, m, u, n,
// p; micro may be written u, U+00B5 or U+03BC and comes out as "u"), or nullopt. Surrounding
// parentheses or brackets and blanks are ignored; whole words (Volt, Volts, Ampere, second...)
// match in any case, symbols keep the case of their prefix (m is milli; M is not known).
std::optional<std::string> known_unit(std::string_view written);

// known_unit(written) when known, else the written text trimmed of blanks and brackets: a file's
// own unit is never dropped, only respelled.
std::string normalise_unit(std::string_view written);

// Seconds per unit for a time unit in any case ("s", "ms", "US", "µs", "second", "(ms)"), or
// nullopt when the text is no time unit.
std::optional<double> seconds_per_unit(std::string_view written);

// "NAME [UNIT]" or "NAME (UNIT)" -> {NAME, UNIT}; no brackets -> {text, ""}.
struct NameAndUnit {
  std::string_view name;
  std::string_view unit;
};
NameAndUnit split_name_and_unit(std::string_view header_cell) noexcept;

} // namespace benderlab::signal::io::detail
