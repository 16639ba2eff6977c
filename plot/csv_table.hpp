#pragma once
// A CSV file with a header line, as strings; numeric columns looked up by name with errors that name the
// file, the line and the column. Lines starting with '#' are comments.
#include <string>
#include <vector>

namespace sievelab::plot {

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> line;  // file line of each row

  // InputError listing the columns there are when `name` is not one of them.
  std::size_t column(const std::string& name) const;
  bool has(const std::string& name) const;
  double number(std::size_t row, std::size_t col) const;  // InputError naming path:line and the column
};

CsvTable read_csv(const std::string& path);

}  // namespace sievelab::plot
