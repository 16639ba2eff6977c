// TOML files that include others: scene files (scene_file.cpp) and sweep files (core/sweep/sweep_file.cpp).
// Every value keeps the toml++ source region it was parsed at (nodes are moved, never copied, while
// merging, and moves keep the region), so errors name the file and line a value came from.
#include "core/scene/toml_includes.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/scene/toml_fields.hpp"

namespace sievelab::scene_detail {

namespace fs = std::filesystem;

std::optional<std::string> read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || fs::is_directory(path)) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

namespace {

toml::table parse_toml(const std::string& text, const std::string& name) {
  try {
    return toml::parse(std::string_view(text), std::string_view(name));
  } catch (const toml::parse_error& e) {
    fail(SourceRef{name, static_cast<int>(e.source().begin.line), ""}, "TOML syntax error: " + std::string(e.description()));
  }
}

// Tables merge key by key; any other value of `src` replaces the one in `dst`. Nodes are moved so that
// they keep their source regions.
void merge_into(toml::table& dst, toml::table&& src) {
  for (auto&& [k, v] : src) {
    toml::node* d = dst.get(k.str());
    if (d && d->is_table() && v.is_table())
      merge_into(*d->as_table(), std::move(*v.as_table()));
    else
      dst.insert_or_assign(k, std::move(v));
  }
}

struct Loading {  // a file being loaded: its name in messages, and what identifies it for cycle detection
  std::string name;
  fs::path id;
};

fs::path identity(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : c;
}

std::vector<Field> include_list(const toml::table& t, const std::string& name) {
  const Field f = field(Table{t, SourceRef{name, 0, ""}}, "include");
  if (!f.node || f.node->is_string()) return f.node ? std::vector<Field>{f} : std::vector<Field>{};
  const toml::array& a = to_array(f, "a string or an array of strings");
  std::vector<Field> out;
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(element(a, f, i));
  return out;
}

struct Reading {  // the files being loaded (for cycles), and where the included texts go (may be null)
  std::vector<Loading> chain;
  std::vector<std::string>* included;
};

toml::table resolve(const std::string& text, const std::string& name, const fs::path& dir, Reading& r);

toml::table load_include(const Field& include, const fs::path& dir, Reading& r) {
  const std::string relative = to_string(include);
  const fs::path path = (dir / relative).lexically_normal();
  const fs::path id = identity(path);
  const auto cycle = std::find_if(r.chain.begin(), r.chain.end(), [&](const Loading& l) { return l.id == id; });
  if (cycle != r.chain.end()) {
    std::string names;
    for (auto it = cycle; it != r.chain.end(); ++it) names += it->name + " -> ";
    fail(include.at, "include cycle: " + names + path.string());
  }
  const std::optional<std::string> text = read_file(path);
  if (!text) fail(include.at, "cannot open included file \"" + relative + "\" (looked for " + path.string() + ")");
  if (r.included) r.included->push_back(*text);
  return resolve(*text, path.string(), path.parent_path(), r);
}

// The file's included files merged in order, then its own content merged over them.
toml::table resolve(const std::string& text, const std::string& name, const fs::path& dir, Reading& r) {
  r.chain.push_back({name, identity(dir / fs::path(name).filename())});
  toml::table own = parse_toml(text, name);
  toml::table merged;
  for (const Field& include : include_list(own, name)) merge_into(merged, load_include(include, dir, r));
  own.erase("include");
  merge_into(merged, std::move(own));
  r.chain.pop_back();
  return merged;
}

}  // namespace

toml::table resolve_includes(const std::string& text, const std::string& name, const fs::path& dir,
                             std::vector<std::string>* included) {
  Reading r{{}, included};
  return resolve(text, name, dir, r);
}

}  // namespace sievelab::scene_detail
