// fourier_gen: Fourier-descriptor grains, ODEC clusters and Fourier–Voronoi packings.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "fourier_gen/cli_commands.h"

int main(int argc, char** argv) {
  CLI::App app{"fourier_gen " FDEM_VERSION
               ": Fourier-descriptor grain shapes, ODEC clusters, Fourier-Voronoi packings"};
  app.require_subcommand(1);
  fdem::cli::add_shape_command(app);
  fdem::cli::add_analyze_command(app);
  fdem::cli::add_cluster_command(app);
  fdem::cli::add_figure_command(app);
  fdem::cli::add_pack_command(app);
  fdem::cli::add_check_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "fourier_gen: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
