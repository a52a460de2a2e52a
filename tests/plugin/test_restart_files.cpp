// Every restart file of a shear reads back (docs/reliability.md, "Restart files").
//
// read_restart keeps only the atoms inside the box. LAMMPS wraps atoms into the box only
// when it rebuilds the neighbour lists, and between two rebuilds the box shrinks under
// the spheres while a rigid body places its spheres in the image nearest their last
// position: at many steps a sphere lies outside the box (measured below on every step),
// and a file written then had one atom too few when read ("Did not assign all atoms
// correctly"). Fix fdem/restart writes every atom wrapped into the box.
#include "integrator_runs.h"
#include "run_helpers.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace {

using namespace fdem::test;

constexpr int kRestartEvery = 7;  // prime: the files fall on every phase of the rebuilds

// in.biaxial, recording each shear step's count of spheres outside the box.
const char* kShearScript = R"in(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
include ${scripts}/in.fdem_consolidate
variable outside atom "(x<xlo)||(x>=xhi)||(y<ylo)||(y>=yhi)"
compute outside all reduce sum v_outside
variable n_outside equal c_outside
variable now equal step
fix outside all print 1 "${now} ${n_outside}" file ${out}/outside.txt screen no
include ${scripts}/in.fdem_shear
)in";

// Reads every file of the list in turn, as in.biaxial_resume's read_restart does.
const char* kReadScript = R"(variable f file ${list}
label next_file
clear
read_restart ${f}
next f
jump SELF next_file
)";

std::set<long> steps_with_a_sphere_outside(const std::string& path) {
  std::set<long> steps;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    long step = 0;
    double outside = 0;
    if (row >> step >> outside && outside > 0) steps.insert(step);
  }
  return steps;
}

TEST(PluginRestart, EveryShearRestartReadsBack) {
  const std::string packing = generated_packing("restart_files", 60, "0.12");
  const std::string out = work_dir("restart_files");
  std::filesystem::remove_all(out);
  write_file(out + ".in", kShearScript);
  const auto r = run_driver(out + ".in",
                            {{"packing", packing}, {"out", out}, {"target_strain", "0.006"},
                             {"strain_rate", "1.0"}, {"restart_every", std::to_string(kRestartEvery)},
                             {"thermo_every", "5000"}},
                            1, out + ".log");
  ASSERT_EQ(r.exit_code, 0) << r.output.substr(r.output.size() > 3000 ? r.output.size() - 3000 : 0);

  std::vector<std::string> files;
  std::set<long> written;
  const std::regex name(R"(shear\.(\d+)\.restart)");
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    std::smatch m;
    const std::string f = e.path().filename().string();
    if (std::regex_match(f, m, name)) {
      files.push_back(e.path().string());
      written.insert(std::stol(m[1]));
    }
  }
  ASSERT_GT(files.size(), 100u);
  // The case the test is about: files written while a sphere was outside the box.
  int outside_files = 0;
  for (long s : steps_with_a_sphere_outside(out + "/outside.txt")) outside_files += written.count(s);
  std::printf("%zu restart files, %d of them written with a sphere outside the box\n", files.size(),
              outside_files);
  ASSERT_GT(outside_files, 0) << "no file was written with a sphere outside the box: the test shows nothing";

  std::ofstream(out + "/files.txt") << [&] {
    std::string list;
    for (const auto& f : files) list += f + "\n";
    return list;
  }();
  write_file(out + "_read.in", kReadScript);
  for (int nprocs : {1, 2}) {
    const std::string log = out + "_read_np" + std::to_string(nprocs) + ".log";
    const auto read = run_driver(out + "_read.in", {{"list", out + "/files.txt"}}, nprocs, log);
    EXPECT_EQ(read.exit_code, 0) << nprocs << " ranks: " << read.output.substr(0, 2000);
    EXPECT_EQ(read.output.find("ERROR"), std::string::npos) << read.output.substr(0, 2000);
    // read_restart prints "  N atoms" once per file it has read completely.
    const std::regex atoms(R"(\n  (\d+) atoms\n)");
    const auto n = std::distance(std::sregex_iterator(read.output.begin(), read.output.end(), atoms),
                                 std::sregex_iterator());
    EXPECT_EQ(static_cast<std::size_t>(n), files.size()) << nprocs << " ranks";
  }
}

}  // namespace
