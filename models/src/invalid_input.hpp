#pragma once
// Builds the message of a std::invalid_argument from text and numbers, so that each check can
// name the offending value next to the equation it breaks in one line.
#include <sstream>
#include <stdexcept>

namespace benderlab::models {

template <class... Parts> [[noreturn]] void throw_invalid_input(const Parts&... parts) {
  std::ostringstream message;
  (message << ... << parts);
  throw std::invalid_argument(message.str());
}

} // namespace benderlab::models
