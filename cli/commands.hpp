#pragma once
// Each subcommand group registers itself on the top-level CLI11 app.
// A group that needs Kokkos opens a Kokkos::ScopeGuard inside its callback.
namespace CLI { class App; }

namespace sievelab::cli {
void add_run_command(CLI::App& app);          // run_command.cpp
void add_batch_command(CLI::App& app);        // batch_command.cpp
void add_info_command(CLI::App& app);         // info_command.cpp
void add_superellipse_command(CLI::App& app);  // superellipse_command.cpp
void add_learn_command(CLI::App& app);  // learn_command.cpp
void add_learn_active_command(CLI::App* learn);  // learn_active_command.cpp (a subcommand of learn)
void add_porosity_command(CLI::App& app);     // porosity_command.cpp (SIEVELAB_ENABLE_OPENVDB)
void add_render_command(CLI::App& app);       // render_command.cpp (SIEVELAB_ENABLE_OSMESA)
void add_plot_command(CLI::App& app);         // plot_command.cpp
void add_sweep_command(CLI::App& app);        // sweep_command.cpp
}  // namespace sievelab::cli
