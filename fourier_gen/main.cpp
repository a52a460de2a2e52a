// fourier_gen: Fourier-descriptor grains, ODEC clusters and Fourier–Voronoi packings.
#include "fdem_version.h"

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "fourier_gen/cli_commands.h"
#include "fourier_gen/interrupt.h"

int main(int argc, char** argv) {
  CLI::App app{"fourier_gen " FDEM_VERSION
               ": Fourier-descriptor grain shapes, ODEC clusters, Fourier-Voronoi packings"};
  app.set_version_flag("--version", fdem::version_line("fourier_gen"), "print the version and exit");
  app.require_subcommand(1);
  fdem::cli::add_shape_command(app);
  fdem::cli::add_analyze_command(app);
  fdem::cli::add_cluster_command(app);
  fdem::cli::add_figure_command(app);
  fdem::cli::add_pack_command(app);
  fdem::cli::add_check_command(app);
  fdem::cli::add_restate_command(app);
  fdem::cli::add_sands_command(app);
  // CLI11 says only "A subcommand is required" for a misspelt one: name it and list them.
  std::string names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names += (names.empty() ? "" : ", ") + sub->get_name();
  if (argc < 2) {
    std::cerr << "fourier_gen: a subcommand is required: one of " << names << " (see --help)\n";
    return 2;
  }
  if (argv[1][0] != '-') {
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) known = known || sub->check_name(argv[1]);
    if (!known) {
      std::cerr << "fourier_gen: unknown subcommand '" << argv[1] << "': valid subcommands are " << names
                << " (see --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const fdem::Interrupted& e) {
    // The writers have removed their temporary files; die by the signal, as the caller expects.
    std::cerr << "fourier_gen: " << e.what() << "; no output written\n";
    std::signal(e.signal, SIG_DFL);
    std::raise(e.signal);
    return 128 + e.signal;
  } catch (const std::exception& e) {
    std::cerr << "fourier_gen: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
