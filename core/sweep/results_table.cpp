#include "core/sweep/results_table.hpp"

#include <hdf5.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "core/io/atomic_write.hpp"
#include "core/io/hdf5_util.hpp"
#include "core/sweep/case_runner.hpp"

namespace sievelab::sweep {
namespace {

constexpr std::size_t kMaxArray = 64;

bool scalar(const nlohmann::json& j) { return j.is_number() || j.is_string() || j.is_boolean() || j.is_null(); }

void flatten(const nlohmann::json& j, const std::string& key, std::vector<std::pair<std::string, nlohmann::json>>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) flatten(it.value(), key.empty() ? it.key() : key + "." + it.key(), out);
  } else if (j.is_array()) {
    if (j.size() > kMaxArray || !std::all_of(j.begin(), j.end(), scalar)) return;
    for (std::size_t i = 0; i < j.size(); ++i) flatten(j[i], key + "[" + std::to_string(i) + "]", out);
  } else if (j.is_boolean()) {
    out.emplace_back(key, j.get<bool>() ? 1 : 0);
  } else if (!j.is_null()) {
    out.emplace_back(key, j);
  }
}

std::string number_text(const nlohmann::json& j) {
  if (j.is_number_integer()) return j.dump();
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, j.get<double>());  // shortest text that reads back exactly
  return std::string(buf, r.ptr);
}

std::string cell_text(const nlohmann::json& j) {
  if (j.is_null()) return "";
  if (j.is_string()) return j.get<std::string>();
  if (j.is_number()) return number_text(j);
  if (j.is_boolean()) return j.get<bool>() ? "1" : "0";
  return j.dump();  // an array parameter value
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_text(const ResultsTable& t) {
  std::ostringstream o;
  for (std::size_t c = 0; c < t.columns.size(); ++c) o << (c ? "," : "") << csv_field(t.columns[c].name);
  o << "\n";
  for (std::size_t r = 0; r < t.rows; ++r) {
    for (std::size_t c = 0; c < t.columns.size(); ++c) o << (c ? "," : "") << csv_field(cell_text(t.columns[c].cells[r]));
    o << "\n";
  }
  return o.str();
}

std::optional<nlohmann::json> read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

// HDF5 names cannot hold '/'.
std::string dataset_name(std::string name) {
  std::replace(name.begin(), name.end(), '/', '_');
  return name;
}

hdf5::Handle tracked_group(hid_t file, const std::string& name) {
  // creation order tracked, so that readers list the columns in table order (ml/table.cpp does)
  const hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  const hid_t g = H5Gcreate2(file, name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT);
  H5Pclose(gcpl);
  if (g < 0) throw hdf5::Error("cannot create group /" + name);
  return hdf5::Handle(g, H5Gclose);
}

void write_text_dataset(hid_t group, const Column& c, std::size_t rows) {
  std::vector<std::string> text(rows);
  std::vector<const char*> ptrs(rows);
  for (std::size_t r = 0; r < rows; ++r) {
    text[r] = cell_text(c.cells[r]);
    ptrs[r] = text[r].c_str();
  }
  hdf5::Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  const hsize_t n = rows;
  hdf5::Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  const std::string name = dataset_name(c.name);
  hdf5::Handle ds(H5Dcreate2(group, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                  H5Dclose);
  if (ds.get() < 0) throw hdf5::Error("cannot create the text column " + name);
  if (rows > 0 && H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0)
    throw hdf5::Error("cannot write the text column " + name);
  hdf5::write_string_attribute(ds.get(), "kind", c.kind);
}

void write_hdf5(const std::string& path, const ResultsTable& t, const Manifest& m) {
  hdf5::QuietErrors quiet;
  write_path_atomic(path, [&](const std::string& tmp) {
    hdf5::Handle file = hdf5::create_file(tmp);
    hdf5::write_string_attribute(file.get(), "sweep", m.name);
    hdf5::write_string_attribute(file.get(), "sweep_file", m.sweep_file);
    hdf5::write_string_attribute(file.get(), "sweep_hash", m.sweep_hash);
    hdf5::write_string_attribute(file.get(), "base_scene", m.base);
    std::vector<std::string> names;
    for (const Column& c : t.columns) names.push_back(c.name);
    hdf5::write_string_attribute(file.get(), "columns", names);
    {
      // numeric columns under /table (what ml::read_hdf5 reads), text columns under /text
      hdf5::Handle numbers = tracked_group(file.get(), "table");
      hdf5::Handle text = tracked_group(file.get(), "text");
      for (const Column& c : t.columns) {
        if (c.text) {
          write_text_dataset(text.get(), c, t.rows);
          continue;
        }
        std::vector<double> v(t.rows, std::numeric_limits<double>::quiet_NaN());
        for (std::size_t r = 0; r < t.rows; ++r)
          if (c.cells[r].is_number()) v[r] = c.cells[r].get<double>();
        hdf5::Handle ds = hdf5::write_dataset(numbers.get(), dataset_name(c.name), {t.rows}, v.empty() ? nullptr : v.data());
        hdf5::write_string_attribute(ds.get(), "kind", c.kind);
      }
    }
    file.close();
  });
}

}  // namespace

std::vector<std::pair<std::string, nlohmann::json>> summary_scalars(const nlohmann::json& summary) {
  std::vector<std::pair<std::string, nlohmann::json>> out;
  if (!summary.is_object()) return out;
  for (auto it = summary.begin(); it != summary.end(); ++it)
    // the whole scene and the names of the run's files are not results
    if (it.key() != "parameters" && it.key() != "outputs") flatten(it.value(), it.key(), out);
  return out;
}

ResultsTable collect_results(const Manifest& m, const SweepDir& d) {
  ResultsTable t;
  t.rows = m.cases.size();
  auto column = [&](const std::string& name, const std::string& kind) -> Column& {
    t.columns.push_back(Column{name, kind, false, std::vector<nlohmann::json>(t.rows)});
    return t.columns.back();
  };
  column("case_index", "case");
  column("case_id", "case");
  column("repeat", "case");
  column("status", "case");
  column("error", "case");
  for (const std::string& key : m.columns) column("param." + key, "parameter");

  std::map<std::string, std::vector<nlohmann::json>> results;  // sorted by key
  for (std::size_t r = 0; r < t.rows; ++r) {
    const ManifestCase& c = m.cases[r];
    const CaseDir cd = d.case_dir(c.id);
    CaseState state = case_state(cd);
    t.columns[0].cells[r] = c.index;
    t.columns[1].cells[r] = c.id;
    t.columns[2].cells[r] = c.repeat;
    for (std::size_t k = 0; k < m.columns.size(); ++k)
      if (c.params.contains(m.columns[k])) t.columns[5 + k].cells[r] = c.params[m.columns[k]];
    if (state == CaseState::done) {
      const auto summary = read_json(cd.summary());
      if (!summary) {
        state = CaseState::failed;
        t.columns[4].cells[r] = "summary.json cannot be read";
      } else {
        for (auto& [key, value] : summary_scalars(*summary)) {
          auto& cells = results[key];
          cells.resize(t.rows);
          cells[r] = value;
        }
      }
    } else if (state == CaseState::failed) {
      const auto f = read_json(cd.failed());
      t.columns[4].cells[r] = f && f->contains("error") ? (*f)["error"] : nlohmann::json("(no record)");
    }
    t.columns[3].cells[r] = state_name(state);
    switch (state) {
      case CaseState::done: ++t.done; break;
      case CaseState::failed: ++t.failed; break;
      case CaseState::interrupted: ++t.interrupted; break;
      default: ++t.pending; break;
    }
  }
  for (auto& [key, cells] : results) {
    cells.resize(t.rows);
    t.columns.push_back(Column{key, "result", false, std::move(cells)});
  }
  for (Column& c : t.columns)
    c.text = std::any_of(c.cells.begin(), c.cells.end(), [](const nlohmann::json& j) { return j.is_string() || j.is_array(); });
  return t;
}

void write_results(const ResultsTable& t, const Manifest& m, const SweepDir& d) {
  write_file_atomic(d.results_csv(), csv_text(t));
  write_hdf5(d.results_h5(), t, m);
  nlohmann::json failed = nlohmann::json::array();
  for (const ManifestCase& c : m.cases) {
    const CaseDir cd = d.case_dir(c.id);
    if (case_state(cd) != CaseState::failed) continue;
    nlohmann::json f = read_json(cd.failed()).value_or(nlohmann::json::object());
    f["id"] = c.id;
    f["index"] = c.index;
    f["params"] = c.params;
    f["log"] = cd.log();
    failed.push_back(f);
  }
  write_file_atomic(d.failed(), failed.dump(2) + "\n");
}

}  // namespace sievelab::sweep
