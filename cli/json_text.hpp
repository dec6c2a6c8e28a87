#pragma once
// JSON as the commands print it: indented by 2, and never an exception for text that is not UTF-8
// (a file name on Linux may hold any bytes): such bytes become U+FFFD, so --json always prints
// its one object.
#include <string>

#include <nlohmann/json.hpp>

namespace benderlab::cli {

template <class Json> std::string json_text(const Json& doc, int indent = 2) {
  return doc.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

} // namespace benderlab::cli
