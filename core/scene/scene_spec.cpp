#include "core/scene/scene_spec.hpp"

#include <algorithm>

namespace sievelab {

std::string SourceRef::str() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  if (!key.empty()) s += ": " + key;
  return s;
}

namespace {

template <class Spec>
int index_by_name(const std::vector<Spec>& parts, const std::string& name) {
  auto it = std::find_if(parts.begin(), parts.end(), [&](const Spec& p) { return p.name == name; });
  return it == parts.end() ? -1 : static_cast<int>(it - parts.begin());
}

}  // namespace

int SceneSpec::class_index(const std::string& name) const { return index_by_name(classes, name); }

int SceneSpec::material_index(const std::string& name) const { return index_by_name(materials, name); }

}  // namespace sievelab
