#pragma once
// Registration of the fourier_gen subcommands: one function per cli_<name>.cpp.
#include <CLI/CLI.hpp>

namespace fdem::cli {
void add_shape_command(CLI::App& app);
void add_analyze_command(CLI::App& app);
void add_cluster_command(CLI::App& app);
void add_figure_command(CLI::App& app);
void add_pack_command(CLI::App& app);
void add_check_command(CLI::App& app);
void add_restate_command(CLI::App& app);
void add_sands_command(CLI::App& app);
}  // namespace fdem::cli
