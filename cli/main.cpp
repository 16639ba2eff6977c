// sievelab: the command-line entry point. Subcommands live in one file each (see commands.hpp).
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "core/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"sievelab " SIEVELAB_VERSION_STRING " - DEM and machine learning for granular screening"};
  app.require_subcommand(1);
  app.set_version_flag("--version", SIEVELAB_VERSION_STRING);
  sievelab::cli::add_run_command(app);
  sievelab::cli::add_batch_command(app);
  sievelab::cli::add_info_command(app);
#ifdef SIEVELAB_HAVE_ML
  sievelab::cli::add_learn_command(app);
#endif
#ifdef SIEVELAB_HAVE_SUPERELLIPSE
  sievelab::cli::add_superellipse_command(app);
#endif
#ifdef SIEVELAB_HAVE_POROSITY
  sievelab::cli::add_porosity_command(app);
#endif
#ifdef SIEVELAB_HAVE_RENDER
  sievelab::cli::add_render_command(app);
#endif
  sievelab::cli::add_plot_command(app);
  sievelab::cli::add_sweep_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "sievelab: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
