#pragma once
// Where the tests' own data (tests/data) and the project's shared public samples
// (../shared/data, absent on some machines) are.
#include <filesystem>

namespace benderlab::test {

inline std::filesystem::path test_data(const std::filesystem::path& relative) {
  return std::filesystem::path(BENDERLAB_TEST_DATA_DIR) / relative;
}

// A scope-file fixture of tests/data/scope/.
inline std::filesystem::path scope_fixture(const char* name) { return test_data("scope") / name; }

inline std::filesystem::path shared_data(const std::filesystem::path& relative) {
  return std::filesystem::path(BENDERLAB_SHARED_DATA_DIR) / relative;
}

} // namespace benderlab::test
