#pragma once
// Helpers of the plugin integration tests: run liggghts_fdem (optionally under mpirun)
// on a script, read the CSV files and LAMMPS dumps it writes.
#include "core/csv_table.h"

#include "../core/test_files.h"  // slurp, write_text

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace fdem::test {

// Directory of the test runs (build tree), created on demand; under a subfolder named
// for FDEM_INTEGRATOR when that is set.
std::string work_dir(const std::string& sub);

struct RunResult {
  int exit_code = -1;
  std::string output;  // screen output (stdout + stderr)
};

// Runs FDEM_DRIVER -in script with -var NAME VALUE for every entry, in FDEM_SOURCE_DIR so
// that the project's input_scripts/ includes resolve. nprocs > 1 uses mpirun. The
// environment variable FDEM_INTEGRATOR, when set, is passed as -var integrator unless
// `vars` gives one: how CTest runs the same tests with each integrator of the grains.
// timeout_s > 0: the run is killed after that many seconds (`timeout`; exit code 124), so
// that a test of a run that must stop never waits for a hung one.
RunResult run_driver(const std::string& script, const std::vector<std::pair<std::string, std::string>>& vars,
                     int nprocs, const std::string& log_path, int timeout_s = 0);

// A script that stops on one rank (error->one): fix fdem/csv cannot open
// '/nonexistent_fdem_dir/x.csv.part' for writing.
extern const char* const kScriptFailingOnOneRank;

// A CSV file the run writes (fix fdem/csv): core/csv_table.h, where a quantity that is
// undefined at a step is NaN.
fdem::CsvTable read_output_csv(const std::string& path);

// One snapshot of a LAMMPS text dump (dump custom / dump local): box and rows.
struct DumpSnapshot {
  long step = 0;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};
std::vector<DumpSnapshot> read_dump(const std::string& path);

// The rows of a `fix print` file whose lines are "STEP VALUE...", by step (comment lines
// skipped).
std::map<long, std::vector<double>> read_printed_rows(const std::string& path);

}  // namespace fdem::test
