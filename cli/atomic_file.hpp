#pragma once
// Output files appear whole or not at all: text goes to "<path>.partial", which is renamed to the
// final name only once everything is written.
#include <filesystem>
#include <string>

namespace benderlab::cli {

// Throws std::runtime_error naming the path when the file cannot be written (the partial file is
// removed).
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

} // namespace benderlab::cli
