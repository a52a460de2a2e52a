// fdem_reduce: recomputes the shear stage's stress and micromechanics from the per-step
// dumps of a run (docs/fdem_reduce.md), and writes rose diagrams.
#include "postproc/reduce_dumps.h"
#include "postproc/rose_diagram.h"

#include "core/atomic_file.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"Recompute stress, fabric, force anisotropy, blocking moment and rotation "
               "mobility from FourierDEM micromechanics dumps"};
  std::string dump_dir, out_dir;
  int rose_bins = 36;
  bool per_grain = false;
  app.add_option("dumps", dump_dir, "directory with contacts.<step>.csv and grains.<step>.csv")
      ->required();
  app.add_option("-o,--out", out_dir, "output directory (created if missing)")->required();
  app.add_option("--rose-bins", rose_bins, "bins over [-pi, pi) of rose.<step>.csv; 0: none")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--per-grain", per_grain, "also write grains_micro.<step>.csv");
  CLI11_PARSE(app, argc, argv);

  try {
    namespace fs = std::filesystem;
    const std::vector<std::int64_t> steps = fdem::dump_steps(dump_dir);
    if (steps.empty())
      throw std::runtime_error("no contacts.<step>.csv / grains.<step>.csv pairs in " + dump_dir);
    fs::create_directories(out_dir);
    std::string csv;
    for (const std::string& c : fdem::reduced_columns()) csv += (csv.empty() ? "" : ",") + c;
    csv += '\n';
    for (std::int64_t step : steps) {
      const fdem::ReducedStep r = fdem::reduce_dump_step(dump_dir, step);
      fdem::append_reduced_row(csv, r);
      if (rose_bins > 0)
        fdem::write_rose_csv((fs::path(out_dir) / fmt::format("rose.{}.csv", step)).string(),
                             fdem::rose_diagram(r.contacts, r.micro, rose_bins));
      if (per_grain)
        fdem::write_per_grain_csv(
            (fs::path(out_dir) / fmt::format("grains_micro.{}.csv", step)).string(), r);
    }
    fdem::write_file_atomically((fs::path(out_dir) / "micro.csv").string(),
                                [&](std::ostream& out) { out << csv; });
    std::cout << fmt::format("fdem_reduce: {} steps ({}..{}) -> {}/micro.csv\n", steps.size(),
                             steps.front(), steps.back(), out_dir);
  } catch (const std::exception& e) {
    std::cerr << "fdem_reduce: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
