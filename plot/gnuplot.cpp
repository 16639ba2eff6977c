#include "plot/gnuplot.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

#include "core/io/atomic_write.hpp"

namespace sievelab::plot {
namespace {

namespace fs = std::filesystem;

std::string sh_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct TempDir {
  std::string dir;
  TempDir() {
    std::string name = (fs::temp_directory_path() / "sievelab_plot_XXXXXX").string();
    if (!::mkdtemp(name.data())) throw std::runtime_error("cannot create a temporary directory for gnuplot");
    dir = name;
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

}  // namespace

std::string gp_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

void render_chart(const Chart& chart, const std::string& out) {
  const TempDir tmp;
  for (const auto& [name, content] : chart.data) {
    std::ofstream f(tmp.dir + "/" + name);
    f << content;
    if (!f) throw std::runtime_error("cannot write gnuplot data to " + tmp.dir);
  }
  write_path_atomic(out, [&](const std::string& png) {
    const std::string script = tmp.dir + "/chart.gp", log = tmp.dir + "/gnuplot.log";
    {
      std::ofstream s(script);
      s << "set terminal pngcairo size " << chart.width << "," << chart.height << " enhanced font 'DejaVu Sans,12'\n"
        << "set output " << gp_quote(fs::absolute(png).string()) << "\n"
        << "set datafile separator ','\n"
        << "cd " << gp_quote(tmp.dir) << "\n"
        << chart.script << "\nunset output\n";
    }
    const std::string cmd = "gnuplot " + sh_quote(script) + " >" + sh_quote(log) + " 2>&1";
    const int status = std::system(cmd.c_str());
    if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::ifstream l(log);
      std::stringstream why;
      why << l.rdbuf();
      if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
        throw std::runtime_error("gnuplot not found (Debian package gnuplot-nox)");
      throw std::runtime_error("gnuplot failed: " + why.str());
    }
    if (!fs::exists(png) || fs::file_size(png) == 0) throw std::runtime_error("gnuplot wrote no picture");
  });
}

}  // namespace sievelab::plot
