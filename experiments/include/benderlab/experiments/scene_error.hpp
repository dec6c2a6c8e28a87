#pragma once
// A scene file that cannot be run as written. The message starts with "file:line:column: key:"
// (or "file: " for what concerns the whole scene), so an editor can jump to the fault.
#include <stdexcept>

namespace benderlab::experiments {

class SceneError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace benderlab::experiments
