#pragma once
// Packing scene files (TOML): the keys of PackSpec in the tables [pack], [box], [particles], [material], [run],
// [analysis] and one [[shape]] per species. Unknown keys and tables are errors naming the key and its line.
#include <string>

#include "core/superellipse/pack_spec.hpp"

namespace sievelab::superellipse {

// Throws std::invalid_argument "FILE:LINE: message" on a syntax error, an unknown key or a bad value.
PackSpec load_pack_scene(const std::string& path);
PackSpec parse_pack_scene(const std::string& text, const std::string& source_name);

}  // namespace sievelab::superellipse
