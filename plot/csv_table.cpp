#include "plot/csv_table.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"

namespace sievelab::plot {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t\r\""));
    const std::size_t end = item.find_last_not_of(" \t\r\"");
    item.erase(end == std::string::npos ? 0 : end + 1);
    out.push_back(item);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  std::string list;
  for (const std::string& h : header) list += (list.empty() ? "" : ", ") + h;
  throw InputError(path + ": no column '" + name + "' (columns: " + list + ")");
}

bool CsvTable::has(const std::string& name) const {
  for (const std::string& h : header)
    if (h == name) return true;
  return false;
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::vector<std::string>& r = rows[row];
  const std::string where = path + ":" + std::to_string(line[row]) + ": column '" + header[col] + "'";
  if (col >= r.size() || r[col].empty()) throw InputError(where + " is empty");
  try {
    std::size_t used = 0;
    const double v = std::stod(r[col], &used);
    if (used != r[col].size() || !std::isfinite(v)) throw std::invalid_argument(r[col]);
    return v;
  } catch (const std::exception&) {
    throw InputError(where + ": '" + r[col] + "' is not a number");
  }
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read '" + path + "': it does not exist or is unreadable");
  CsvTable t;
  t.path = path;
  std::string text;
  int lineno = 0;
  while (std::getline(in, text)) {
    ++lineno;
    if (text.empty() || text[0] == '#' || text.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (t.header.empty()) {
      t.header = split(text);
      continue;
    }
    t.rows.push_back(split(text));
    t.line.push_back(lineno);
  }
  if (t.header.empty()) throw InputError(path + ": no header line");
  if (t.rows.empty()) throw InputError(path + ": no data rows");
  return t;
}

}  // namespace sievelab::plot
