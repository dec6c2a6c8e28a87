#pragma once
// Option validators with messages a researcher can read ("must be a finite number > 0"), where
// CLI11's own print the whole double range.
#include <CLI/CLI.hpp>

namespace benderlab::cli {

extern const CLI::Validator positive_finite;
extern const CLI::Validator non_negative_finite;

} // namespace benderlab::cli
