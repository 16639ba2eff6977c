#pragma once
// TOML files that include others (scene files and sweep files): `include = "base.toml"` or an array of
// names, top level only, relative to the including file's folder. The included files are loaded first, in
// the order listed, each with its own includes; then the file's own content is merged over them: tables
// key by key, every other value (arrays too) replaced whole. An include cycle and a missing included file
// are InputErrors naming the file and the line of the `include`.
#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sievelab::scene_detail {

// The file's content, or nothing where it cannot be read.
std::optional<std::string> read_file(const std::filesystem::path& path);

// `text` (the file `name`, in folder `dir`) with its includes resolved and merged. With `included`, the
// text of every included file is appended to it, in the order they were read (what a content hash of the
// whole must cover).
toml::table resolve_includes(const std::string& text, const std::string& name, const std::filesystem::path& dir,
                             std::vector<std::string>* included = nullptr);

}  // namespace sievelab::scene_detail
