#pragma once
// Tables of named numeric columns (features and targets), read from CSV or HDF5.
//
// CSV: first line is the header; a header cell "name [unit]" gives the column a unit. Every other cell
//      must be a finite number. Blank lines are skipped.
// HDF5: every 1-D floating-point dataset directly under the group `/table` (or under `/` when there is
//      no `/table`) is one column; its optional string attribute "unit" is the unit. All the same length. Columns come in
//      creation order where the file tracks it (write_hdf5 does), else alphabetically.
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace sievelab::ml {

struct Table {
  std::vector<std::string> names;
  std::vector<std::string> units;  // same length as names; "" when not given
  Eigen::MatrixXd values;          // rows = samples, cols = columns
  std::string source;              // file it came from (for error messages)
  std::size_t skipped_rows = 0;    // rows of a sweep's results table left out (cases not done)

  Eigen::Index rows() const { return values.rows(); }
  // Index of a column; throws naming the file, the column and the columns present.
  Eigen::Index column(const std::string& name) const;
  // The given columns, in the given order (rows = samples).
  Eigen::MatrixXd select(const std::vector<std::string>& columns) const;
  std::vector<std::string> units_of(const std::vector<std::string>& columns) const;
};

Table read_csv(const std::string& path);
Table read_hdf5(const std::string& path);
// By extension: .h5/.hdf5 -> HDF5, anything else -> CSV.
Table read_table(const std::string& path);
// Only `columns`, in that order; the other columns may hold anything (text, empty cells). A CSV with a
// `status` column (a sweep's results.csv, core/sweep/results_table.hpp) gives its rows with status
// "done" only, and counts the others in skipped_rows.
Table read_table(const std::string& path, const std::vector<std::string>& columns);
Table read_csv_columns(const std::string& path, const std::vector<std::string>& columns);  // empty: every column (read_csv)

// Atomic writes (temporary name, then rename).
void write_csv(const std::string& path, const Table& table);
void write_hdf5(const std::string& path, const Table& table);

// Split "name [unit]" into name and unit.
void split_name_unit(const std::string& cell, std::string& name, std::string& unit);
}  // namespace sievelab::ml
