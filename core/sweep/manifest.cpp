#include "core/sweep/manifest.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "core/io/atomic_write.hpp"
#include "core/version.hpp"

namespace sievelab::sweep {
namespace {

constexpr const char* kFormat = "sievelab-sweep-1";

nlohmann::json case_json(const ManifestCase& c) {
  return {{"index", c.index}, {"id", c.id},   {"repeat", c.repeat},
          {"params", c.params}, {"set", c.set}, {"scene_hash", c.scene_hash}};
}

std::string set_text(const std::vector<std::string>& set) {
  std::string out;
  for (const std::string& s : set) out += (out.empty() ? "" : " ") + s;
  return out.empty() ? "(none)" : out;
}

}  // namespace

Manifest make_manifest(const SweepSpec& s, const std::vector<Case>& cases) {
  Manifest m;
  m.sweep_file = std::filesystem::absolute(s.file).lexically_normal().string();
  m.sweep_hash = s.content_hash;
  m.name = s.name;
  m.description = s.description;
  m.base = s.base;
  m.columns = param_columns(s);
  for (const Case& c : cases) {
    ManifestCase mc;
    mc.index = c.index;
    mc.id = c.id;
    mc.repeat = c.repeat;
    for (const Value& v : c.params) mc.params[v.key] = v.json;
    mc.set = c.set;
    mc.scene_hash = c.scene_hash;
    m.cases.push_back(std::move(mc));
  }
  return m;
}

nlohmann::json to_json(const Manifest& m) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = SIEVELAB_VERSION_STRING;
  j["name"] = m.name;
  j["description"] = m.description;
  j["sweep_file"] = m.sweep_file;
  j["sweep_hash"] = m.sweep_hash;
  j["base_scene"] = m.base;
  j["columns"] = m.columns;
  j["cases"] = nlohmann::json::array();
  for (const ManifestCase& c : m.cases) j["cases"].push_back(case_json(c));
  return j;
}

Manifest read_manifest(const SweepDir& d) {
  std::ifstream in(d.manifest());
  if (!in) throw InputError(d.dir + ": no sweep.json (not a sweep folder, or the sweep never started)");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("format") != kFormat)
      throw InputError(d.manifest() + ": format " + j.at("format").dump() + ", expected \"" + kFormat + "\"");
    Manifest m;
    m.name = j.at("name");
    m.description = j.value("description", "");
    m.sweep_file = j.at("sweep_file");
    m.sweep_hash = j.at("sweep_hash");
    m.base = j.at("base_scene");
    m.columns = j.at("columns").get<std::vector<std::string>>();
    for (const nlohmann::json& c : j.at("cases")) {
      ManifestCase mc;
      mc.index = c.at("index");
      mc.id = c.at("id");
      mc.repeat = c.at("repeat");
      mc.params = c.at("params");
      mc.set = c.at("set").get<std::vector<std::string>>();
      mc.scene_hash = c.at("scene_hash");
      m.cases.push_back(std::move(mc));
    }
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(d.manifest() + ": not a valid sweep manifest: " + e.what());
  }
}

std::string write_or_check_manifest(const SweepDir& d, const Manifest& m, bool write) {
  namespace fs = std::filesystem;
  if (!fs::exists(d.manifest())) {
    if (!write) return "";
    fs::create_directories(d.cases());
    write_file_atomic(d.manifest(), to_json(m).dump(1) + "\n");
    return "";
  }
  const Manifest old = read_manifest(d);
  const std::string advice = "; finish the old sweep with its own file, or give the changed sweep a new --out";
  if (old.cases.size() != m.cases.size())
    throw InputError(d.dir + " holds the sweep of " + old.sweep_file + " with " + std::to_string(old.cases.size()) +
                     " cases; " + m.sweep_file + " now gives " + std::to_string(m.cases.size()) + advice);
  for (std::size_t i = 0; i < m.cases.size(); ++i) {
    const ManifestCase &a = old.cases[i], &b = m.cases[i];
    if (a.id != b.id || a.set != b.set)
      throw InputError(d.dir + " holds the sweep of " + old.sweep_file + ", whose case " + a.id + " was: " +
                       set_text(a.set) + "; " + m.sweep_file + " now gives case " + b.id + ": " + set_text(b.set) + advice);
    if (a.scene_hash != b.scene_hash)
      throw InputError(d.dir + ": the scene of case " + a.id + " is not the one the sweep started with (" + m.base +
                       ", or a file it includes, was changed)" + advice);
  }
  if (old.sweep_hash == m.sweep_hash && old.base == m.base) return "";
  if (!write) return m.sweep_file + " changed since the sweep started, but its cases did not";
  Manifest updated = old;
  updated.sweep_hash = m.sweep_hash;
  updated.sweep_file = m.sweep_file;
  updated.base = m.base;
  write_file_atomic(d.manifest(), to_json(updated).dump(1) + "\n");
  return m.sweep_file + " changed since the sweep started, but its cases did not; continuing";
}

}  // namespace sievelab::sweep
