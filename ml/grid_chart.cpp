#include "ml/grid_chart.hpp"

#include <cstdlib>

#include "ml/atomic_write.hpp"

namespace sievelab::ml {

void write_grid_csv(const std::string& path, const GridAxes& axes, const std::vector<double>& rows,
                    const std::vector<double>& columns, const Eigen::MatrixXd& values) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << axes.row_header << "," << axes.column_header << "," << axes.value_header << "\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      for (std::size_t j = 0; j < columns.size(); ++j)
        out << rows[i] << "," << columns[j] << "," << values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) << "\n";
      out << "\n";
    }
  });
}

int write_contour_script(const std::string& script_path, const std::string& csv_path, const std::string& png_path,
                         const GridAxes& axes, bool run) {
  write_file_atomically(script_path, [&](std::ostream& out) {
    out << "# " << axes.title << ". Run: gnuplot " << script_path << "\n"
        << "set terminal pngcairo size 900,700\n"
        << "set output '" << png_path << "'\n"
        << "set datafile separator ','\n"
        << "set xlabel '" << axes.x_label << "'\nset ylabel '" << axes.y_label << "'\nset title '" << axes.title << "'\n"
        << "set view map\nset pm3d at b\nset contour base\nset cntrparam levels auto 8\n"
        << "set palette rgbformulae 33,13,10\n"
        << "splot '" << csv_path << "' skip 1 using 2:1:3 with pm3d notitle, \\\n"
        << "      '" << csv_path << "' skip 1 using 2:1:3 nosurface with lines lc rgb 'black' notitle\n";
  });
  if (!run) return 0;
  const std::string cmd = "gnuplot '" + script_path + "' 2>/dev/null";
  return std::system(cmd.c_str());
}
}  // namespace sievelab::ml
