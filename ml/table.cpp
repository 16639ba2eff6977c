#include "ml/table.hpp"

#include <hdf5.h>

#include <cerrno>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "ml/atomic_write.hpp"
#include "ml/error.hpp"

namespace sievelab::ml {
namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n\"");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n\"");
  return s.substr(b, e - b + 1);
}

// Cells of one CSV line; a cell in double quotes may hold commas, and "" in it is one quote (RFC 4180, as
// the sweep's results.csv writes text).
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') cell += '"', ++i;
      else if (ch == '"') quoted = false;
      else cell += ch;
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell += ch;
    }
  }
  cells.push_back(trim(cell));
  return cells;
}

bool is_blank(const std::string& s) { return s.find_first_not_of(" \t\r\n") == std::string::npos; }

std::string list_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}
}  // namespace

void split_name_unit(const std::string& cell, std::string& name, std::string& unit) {
  // "name [unit]": the bracket after a space and closing the cell; "counts[0]" (an array element of a
  // sweep table) is a name
  const std::string c = trim(cell);
  const auto open = c.rfind(" [");
  const auto close = c.size() - 1;
  if (open != std::string::npos && !c.empty() && c[close] == ']') {
    name = trim(c.substr(0, open));
    unit = trim(c.substr(open + 2, close - open - 2));
  } else {
    name = trim(cell);
    unit.clear();
  }
}

Eigen::Index Table::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<Eigen::Index>(i);
  throw MlError("'" + source + "': no column '" + name + "' (columns present: " + list_names(names) + ")");
}

Eigen::MatrixXd Table::select(const std::vector<std::string>& columns) const {
  Eigen::MatrixXd out(values.rows(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t j = 0; j < columns.size(); ++j) out.col(static_cast<Eigen::Index>(j)) = values.col(column(columns[j]));
  return out;
}

std::vector<std::string> Table::units_of(const std::vector<std::string>& columns) const {
  std::vector<std::string> out;
  for (const auto& c : columns) out.push_back(units[static_cast<std::size_t>(column(c))]);
  return out;
}

Table read_csv(const std::string& path) { return read_csv_columns(path, {}); }

namespace {
struct Hdf5Columns {
  std::vector<std::string> names;
};

herr_t collect_dataset(hid_t group, const char* name, const H5L_info_t*, void* data) {
  const hid_t obj = H5Oopen(group, name, H5P_DEFAULT);
  if (obj < 0) return 0;
  if (H5Iget_type(obj) == H5I_DATASET) static_cast<Hdf5Columns*>(data)->names.emplace_back(name);
  H5Oclose(obj);
  return 0;
}

std::string read_string_attribute(hid_t obj, const char* attr_name) {
  if (H5Aexists(obj, attr_name) <= 0) return "";
  const hid_t attr = H5Aopen(obj, attr_name, H5P_DEFAULT);
  const hid_t type = H5Aget_type(attr);
  std::string out;
  if (H5Tget_class(type) == H5T_STRING) {
    if (H5Tis_variable_str(type) > 0) {
      char* buf = nullptr;
      const hid_t mem = H5Tcopy(H5T_C_S1);
      H5Tset_size(mem, H5T_VARIABLE);
      if (H5Aread(attr, mem, &buf) >= 0 && buf) {
        out = buf;
        H5free_memory(buf);
      }
      H5Tclose(mem);
    } else {
      const std::size_t n = H5Tget_size(type);
      std::string buf(n, '\0');
      const hid_t mem = H5Tcopy(H5T_C_S1);
      H5Tset_size(mem, n);
      if (H5Aread(attr, mem, buf.data()) >= 0) out = buf.c_str();
      H5Tclose(mem);
    }
  }
  H5Tclose(type);
  H5Aclose(attr);
  return out;
}
}  // namespace

Table read_hdf5(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw MlError("cannot open HDF5 table '" + path + "'");
  const bool has_table = H5Lexists(file, "table", H5P_DEFAULT) > 0;
  const hid_t group = H5Gopen2(file, has_table ? "table" : "/", H5P_DEFAULT);
  Hdf5Columns cols;
  // creation order when the writer tracked it (write_hdf5 does), otherwise alphabetical
  if (H5Literate(group, H5_INDEX_CRT_ORDER, H5_ITER_INC, nullptr, collect_dataset, &cols) < 0) {
    cols.names.clear();
    H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_dataset, &cols);
  }
  Table t;
  t.source = path;
  std::vector<std::vector<double>> columns;
  std::string error;
  for (const auto& name : cols.names) {
    const hid_t ds = H5Dopen2(group, name.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(ds);
    const hid_t type = H5Dget_type(ds);
    const int rank = H5Sget_simple_extent_ndims(space);
    hsize_t n = 0;
    if (rank == 1) H5Sget_simple_extent_dims(space, &n, nullptr);
    if (rank != 1 || (H5Tget_class(type) != H5T_FLOAT && H5Tget_class(type) != H5T_INTEGER)) {
      error = "'" + path + "': dataset '" + name + "' is not a 1-D numeric column";
    } else {
      std::vector<double> v(n);
      if (n > 0 && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
        error = "'" + path + "': cannot read dataset '" + name + "'";
      t.names.push_back(name);
      t.units.push_back(read_string_attribute(ds, "unit"));
      columns.push_back(std::move(v));
    }
    H5Tclose(type);
    H5Sclose(space);
    H5Dclose(ds);
    if (!error.empty()) break;
  }
  H5Gclose(group);
  H5Fclose(file);
  if (!error.empty()) throw MlError(error);
  if (columns.empty()) throw MlError("'" + path + "': no numeric datasets under " + (has_table ? "/table" : "/"));
  const std::size_t n = columns.front().size();
  t.values.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t j = 0; j < columns.size(); ++j) {
    if (columns[j].size() != n)
      throw MlError("'" + path + "': column '" + t.names[j] + "' has " + std::to_string(columns[j].size()) +
                    " rows, expected " + std::to_string(n) + " like '" + t.names[0] + "'");
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(columns[j][i]))
        throw MlError("'" + path + "' column '" + t.names[j] + "' row " + std::to_string(i) + ": value is not finite (NaN or Inf)");
      t.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = columns[j][i];
    }
  }
  return t;
}

Table read_table(const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  if (ext == ".h5" || ext == ".hdf5") return read_hdf5(path);
  return read_csv(path);
}

Table read_csv_columns(const std::string& path, const std::vector<std::string>& columns) {
  std::ifstream in(path);
  if (!in) throw MlError("cannot open table '" + path + "'");
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!is_blank(line)) break;
  }
  if (is_blank(line)) throw MlError("'" + path + "': empty file, expected a header line of column names");
  std::vector<std::string> names, units;
  for (const auto& cell : split_csv_line(line)) {
    std::string name, unit;
    split_name_unit(cell, name, unit);
    if (name.empty()) throw MlError("'" + path + "' line " + std::to_string(line_no) + ": empty column name in header");
    names.push_back(name);
    units.push_back(unit);
  }
  const bool all = columns.empty();  // the whole table: every cell a number, no row left out
  const std::vector<std::string>& wanted = all ? names : columns;
  Table t;
  t.source = path;
  std::vector<std::size_t> index;
  for (const auto& w : wanted) {
    const auto it = std::find(names.begin(), names.end(), w);
    if (it == names.end()) throw MlError("'" + path + "': no column '" + w + "' (columns present: " + list_names(names) + ")");
    if (std::find(it + 1, names.end(), w) != names.end())
      throw MlError("'" + path + "': column '" + w + "' appears twice in the header");
    index.push_back(static_cast<std::size_t>(it - names.begin()));
    t.names.push_back(w);
    t.units.push_back(units[index.back()]);
  }
  const auto status = std::find(names.begin(), names.end(), "status");
  const bool sweep = !all && status != names.end();
  const std::size_t status_col = static_cast<std::size_t>(status - names.begin());
  std::vector<double> data;
  std::size_t rows = 0, skipped = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (is_blank(line)) continue;
    const auto cells = split_csv_line(line);
    if (cells.size() != names.size())
      throw MlError("'" + path + "' line " + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                    " cells, expected " + std::to_string(names.size()) + " (one per header column)");
    if (sweep && cells[status_col] != "done") {
      ++skipped;
      continue;
    }
    for (std::size_t j = 0; j < index.size(); ++j) {
      const std::string& c = cells[index[j]];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || end != c.c_str() + c.size() || errno == ERANGE)
        throw MlError("'" + path + "' line " + std::to_string(line_no) + ", column '" + wanted[j] + "': '" + c +
                      "' is not a number");
      if (!std::isfinite(v))
        throw MlError("'" + path + "' line " + std::to_string(line_no) + ", column '" + wanted[j] + "': value '" + c +
                      "' is not finite (NaN or Inf)");
      data.push_back(v);
    }
    ++rows;
  }
  if (sweep && rows == 0) throw MlError("'" + path + "': no rows of done cases");
  t.values.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(wanted.size()));
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t k = 0; k < wanted.size(); ++k)
      t.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = data[i * wanted.size() + k];
  t.skipped_rows = skipped;
  return t;
}

Table read_table(const std::string& path, const std::vector<std::string>& columns) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  if (ext == ".h5" || ext == ".hdf5") {
    const Table all = read_hdf5(path);
    Table t;
    t.source = path;
    t.names = columns;
    t.units = all.units_of(columns);
    t.values = all.select(columns);
    return t;
  }
  return read_csv_columns(path, columns);
}

void write_csv(const std::string& path, const Table& table) {
  write_file_atomically(path, [&](std::ostream& out) {
    for (std::size_t j = 0; j < table.names.size(); ++j) {
      out << (j ? "," : "") << table.names[j];
      if (j < table.units.size() && !table.units[j].empty()) out << " [" << table.units[j] << "]";
    }
    out << "\n";
    for (Eigen::Index i = 0; i < table.values.rows(); ++i) {
      for (Eigen::Index j = 0; j < table.values.cols(); ++j) out << (j ? "," : "") << table.values(i, j);
      out << "\n";
    }
  });
}

void write_hdf5(const std::string& path, const Table& table) {
  write_path_atomically(path, [&](const std::string& tmp) {
    const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0) throw MlError("cannot create HDF5 file '" + tmp + "'");
    const hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
    H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    const hid_t group = H5Gcreate2(file, "table", H5P_DEFAULT, gcpl, H5P_DEFAULT);
    H5Pclose(gcpl);
    bool ok = group >= 0;
    for (std::size_t j = 0; ok && j < table.names.size(); ++j) {
      const hsize_t n = static_cast<hsize_t>(table.values.rows());
      const hid_t space = H5Screate_simple(1, &n, nullptr);
      const hid_t ds = H5Dcreate2(group, table.names[j].c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      Eigen::VectorXd col = table.values.col(static_cast<Eigen::Index>(j));
      ok = ds >= 0 && H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, col.data()) >= 0;
      const std::string unit = j < table.units.size() ? table.units[j] : "";
      if (ok && !unit.empty()) {
        const hid_t str = H5Tcopy(H5T_C_S1);
        H5Tset_size(str, unit.size());
        const hid_t aspace = H5Screate(H5S_SCALAR);
        const hid_t attr = H5Acreate2(ds, "unit", str, aspace, H5P_DEFAULT, H5P_DEFAULT);
        ok = H5Awrite(attr, str, unit.c_str()) >= 0;
        H5Aclose(attr);
        H5Sclose(aspace);
        H5Tclose(str);
      }
      if (ds >= 0) H5Dclose(ds);
      H5Sclose(space);
    }
    if (group >= 0) H5Gclose(group);
    H5Fclose(file);
    if (!ok) throw MlError("writing HDF5 table '" + path + "' failed");
  });
}
}  // namespace sievelab::ml
