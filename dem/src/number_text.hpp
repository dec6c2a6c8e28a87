#pragma once
// Numbers in error messages: shortest general form, so 5e-07 m reads as such and not as 0.000000.
#include <sstream>
#include <string>

namespace benderlab::dem {

inline std::string number_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

} // namespace benderlab::dem
