#pragma once
// The built-in specimen of `benderlab run`: a compression scene (docs/scene-format.md) small
// enough to prepare and load in a few minutes on 2 cores.
#include <string_view>

namespace benderlab::cli {

std::string_view built_in_clay_scene_toml();

} // namespace benderlab::cli
