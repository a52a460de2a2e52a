#include "run_helpers.h"

#include <unistd.h>

#include <array>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fdem::test {

std::string work_dir(const std::string& sub) {
  // The same test runs once per integrator (FDEM_INTEGRATOR): each keeps its own files.
  const char* integrator = std::getenv("FDEM_INTEGRATOR");
  const std::string dir = std::string(FDEM_TEST_WORKDIR) + "/" +
                          (integrator && *integrator ? std::string(integrator) + "/" : "") + sub;
  std::filesystem::create_directories(dir);
  return dir;
}

RunResult run_driver(const std::string& script,
                     const std::vector<std::pair<std::string, std::string>>& vars, int nprocs,
                     const std::string& log_path, int timeout_s) {
  std::string cmd = "cd '" FDEM_SOURCE_DIR "' && ";
  if (timeout_s > 0) cmd += "timeout -k 5 " + std::to_string(timeout_s) + " ";
  if (nprocs > 1) {
    cmd += "mpirun -np " + std::to_string(nprocs) + " --oversubscribe ";
    if (geteuid() == 0) cmd += "--allow-run-as-root ";
  }
  cmd += "'" FDEM_DRIVER "' -in '" + script + "' -log '" + log_path + "'";
  bool integrator_given = false;
  for (const auto& [name, value] : vars) {
    cmd += " -var " + name + " '" + value + "'";
    integrator_given = integrator_given || name == "integrator";
  }
  if (const char* integrator = std::getenv("FDEM_INTEGRATOR"); integrator && !integrator_given)
    cmd += std::string(" -var integrator '") + integrator + "'";
  cmd += " 2>&1";
  RunResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + cmd);
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fdem::CsvTable read_output_csv(const std::string& path) {
  fdem::CsvReadOptions opt;
  opt.allow_non_finite = true;
  return fdem::read_csv_table(path, opt);
}

std::vector<DumpSnapshot> read_dump(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<DumpSnapshot> out;
  std::string line;
  long nrows = 0;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
      out.emplace_back();
      std::getline(in, line);
      out.back().step = std::stol(line);
    } else if (line.rfind("ITEM: NUMBER OF", 0) == 0) {
      std::getline(in, line);
      nrows = std::stol(line);
    } else if (line.rfind("ITEM: BOX BOUNDS", 0) == 0) {
      for (int d = 0; d < 3; ++d) {
        std::getline(in, line);
        std::stringstream(line) >> out.back().lo[d] >> out.back().hi[d];
      }
    } else if (line.rfind("ITEM: ATOMS", 0) == 0 || line.rfind("ITEM: ENTRIES", 0) == 0) {
      std::stringstream ss(line.substr(line.find(':') + 1));
      std::string word;
      ss >> word;  // ATOMS / ENTRIES
      while (ss >> word) out.back().columns.push_back(word);
      for (long k = 0; k < nrows && std::getline(in, line); ++k) {
        std::stringstream rs(line);
        std::vector<double> row;
        double v;
        while (rs >> v) row.push_back(v);
        out.back().rows.push_back(row);
      }
    }
  }
  return out;
}

const char* const kScriptFailingOnOneRank = R"(units si
atom_style granular
atom_modify map array
boundary p p f
newton off
region cell block 0 1 0 1 -0.02 0.02 units box
create_box 1 cell
fix c all fdem/csv 10 /nonexistent_fdem_dir/x.csv step step
)";

std::map<long, std::vector<double>> read_printed_rows(const std::string& path) {
  std::map<long, std::vector<double>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    long step = 0;
    if (!(fields >> step)) continue;
    std::vector<double>& values = rows[step];
    for (double v; fields >> v;) values.push_back(v);
  }
  return rows;
}

}  // namespace fdem::test
