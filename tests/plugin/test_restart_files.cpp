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

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <tuple>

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
  for (const auto& [step, values] : read_printed_rows(path))
    if (!values.empty() && values[0] > 0) steps.insert(step);
  return steps;
}

TEST(PluginRestart, EveryShearRestartReadsBack) {
  const std::string packing = generated_packing("restart_files", 60, "0.12");
  const std::string out = work_dir("restart_files");
  std::filesystem::remove_all(out);
  write_text(out + ".in", kShearScript);
  // LAMMPS's trigger, which rebuilds (and wraps) on every atom's whole displacement: with
  // it this run writes files while a sphere is outside the box; with the affine trigger
  // none of its files falls on such a step, and the test would show nothing.
  const auto r = run_driver(out + ".in",
                            {{"packing", packing}, {"out", out}, {"target_strain", "0.006"},
                             {"neighbor_trigger", "lammps"},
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
  write_text(out + "_read.in", kReadScript);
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

// ---- A resumed shear is the same run (docs/reliability.md, "DEM runs") ----
//
// The shear of a small generated packing with a restart file every kSameRunRestartEvery
// steps and a full-precision dump of every sphere; resumed (input_scripts/in.biaxial_resume)
// from several of its files, among them files written at a step where a sphere was
// outside the box, on as many ranks. Every dump snapshot after the restart step and every
// CSV row from it on must be the uninterrupted run's, byte for byte.

namespace {

constexpr int kSameRunRestartEvery = 97;  // prime: the files fall on every phase of the rebuilds
constexpr int kSameRunOutputEvery = 50;

// The consolidation of these tests is shortened by a faster servo (it is not what they test).
std::vector<std::pair<std::string, std::string>> same_run_vars(const std::string& out,
                                                               const std::string& integrator) {
  return {{"out", out}, {"integrator", integrator}, {"target_strain", "0.004"},
          {"strain_rate", "1.0"}, {"output_every", std::to_string(kSameRunOutputEvery)},
          {"restart_every", std::to_string(kSameRunRestartEvery)}, {"thermo_every", "100000"},
          {"servo_gain", "8"}, {"servo_max_rate", "4"}};
}

const char* kExactDump =
    "dump exact all custom ${output_every} ${out}/exact.dump id x y vx vy omegax omegay omegaz\n"
    "dump_modify exact format \"%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g\" sort id\n";

const char* kOutsideCount =
    "variable outside atom \"(x<xlo)||(x>=xhi)||(y<ylo)||(y>=yhi)\"\n"
    "compute outside all reduce sum v_outside\n"
    "variable n_outside equal c_outside\n"
    "variable now equal step\n"
    "fix outside all print 1 \"${now} ${n_outside}\" file ${out}/outside.txt screen no\n";

// in.biaxial with the dump and the count of spheres outside the box at the end of every
// step (before the box move).
std::string full_script() {
  std::string s = kShearScript;
  const std::string shear = "include ${scripts}/in.fdem_shear\n";
  s.insert(s.find(shear), kExactDump);
  return s;
}

// input_scripts/in.biaxial_resume as it is, with the same dump and count before the shear.
std::string resume_script() {
  std::string s = slurp(std::string(FDEM_SOURCE_DIR) + "/input_scripts/in.biaxial_resume");
  const std::string shear = "include ${scripts}/in.fdem_shear";
  const auto at = s.rfind(shear);
  EXPECT_NE(at, std::string::npos) << "in.biaxial_resume does not include in.fdem_shear";
  if (at != std::string::npos) s.insert(at, std::string(kExactDump) + kOutsideCount);
  return s;
}

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

// Dump snapshots by step, each as its text.
std::map<long, std::string> dump_snapshots(const std::string& path) {
  std::map<long, std::string> out;
  const auto lines = lines_of(path);
  long step = -1;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (lines[k] == "ITEM: TIMESTEP" && k + 1 < lines.size()) step = std::stol(lines[k + 1]);
    if (step >= 0) out[step] += lines[k] + "\n";
  }
  return out;
}

// CSV data rows by step (header and comments skipped), each as its text.
std::map<long, std::string> csv_rows(const std::string& path) {
  std::map<long, std::string> out;
  const auto lines = lines_of(path);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (lines[k].empty() || lines[k][0] == '#' || lines[k].rfind("step,", 0) == 0) continue;
    out[std::stol(lines[k].substr(0, lines[k].find(',')))] = lines[k];
  }
  return out;
}

std::vector<long> restart_steps(const std::string& dir) {
  std::vector<long> steps;
  const std::regex name(R"(shear\.(\d+)\.restart)");
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::smatch m;
    const std::string f = e.path().filename().string();
    if (std::regex_match(f, m, name)) steps.push_back(std::stol(m[1]));
  }
  std::sort(steps.begin(), steps.end());
  return steps;
}

std::string fmt_strain(double e) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", e);
  return buf;
}

std::string tail_of(const std::string& s) { return s.substr(s.size() > 3000 ? s.size() - 3000 : 0); }

// Resumes the run in `out` (its dump, CSV and files) from its file of each step and
// requires every dump snapshot after the step and every CSV row from it on to be the run's.
void expect_same_run_from(const std::string& out, const std::set<long>& chosen, const std::string& integrator,
                          int nprocs, const std::set<long>& outside, const std::string& target,
                          long restart_every = kSameRunRestartEvery) {
  const auto full_dump = dump_snapshots(out + "/exact.dump");
  const auto full_csv = csv_rows(out + "/shear.csv");
  write_text(out + "_resume.in", resume_script());
  for (long step : chosen) {
    const std::string part = out + "_resumed" + std::to_string(step);
    std::filesystem::remove_all(part);
    auto vars = same_run_vars(part, integrator);
    vars.push_back({"resume", out + "/shear." + std::to_string(step) + ".restart"});
    for (auto& [k, v] : vars) {
      if (k == "target_strain") v = target;
      if (k == "restart_every") v = std::to_string(restart_every);
    }
    const auto r = run_driver(out + "_resume.in", vars, nprocs, part + ".log", 300);
    ASSERT_EQ(r.exit_code, 0) << tail_of(r.output);
    const auto dump = dump_snapshots(part + "/exact.dump");
    const auto csv = csv_rows(part + "/shear.csv");
    std::size_t snapshots = 0, rows = 0;
    for (const auto& [s, text] : dump) {
      if (s <= step) continue;  // the restart step's own snapshot shows the setup's forces
      ASSERT_TRUE(full_dump.count(s)) << "step " << s;
      ASSERT_EQ(text, full_dump.at(s)) << integrator << ", " << nprocs << " ranks, resumed at " << step
                                       << ": the dump of step " << s << " differs";
      ++snapshots;
    }
    for (const auto& [s, row] : csv) {
      ASSERT_TRUE(full_csv.count(s)) << "step " << s;
      ASSERT_EQ(row, full_csv.at(s)) << integrator << ", " << nprocs << " ranks, resumed at " << step
                                     << ": the shear.csv row of step " << s << " differs";
      ++rows;
    }
    ASSERT_FALSE(csv.empty());
    // From the restart step's row (the first multiple of the interval at or after it).
    EXPECT_EQ(csv.begin()->first, full_csv.lower_bound(step)->first) << "resumed at " << step;
    EXPECT_EQ(csv.rbegin()->first, full_csv.rbegin()->first) << "the resumed shear ends where the run did";
    EXPECT_GT(snapshots, 3u);
    // The rotations since the start of shear continue (the column restarted from 0).
    EXPECT_GT(read_output_csv(part + "/shear.csv").at(0, "rotation_mobility"), 0.0);
    std::printf("[%s, %d ranks] resumed at step %ld%s: %zu dumps and %zu rows equal byte for byte\n",
                integrator.c_str(), nprocs, step, outside.count(step) ? " (a sphere outside the box)" : "",
                snapshots, rows);
  }
}

// The run resumed from restart files of a short shear; for clumps also from a file
// written while a sphere lies outside the box, which happens only after more strain:
// a shear of the consolidated sample without restart files finds the first such step S,
// the same shear with a restart file every S steps writes its one file there (the two
// are the same run up to S), and the run resumed from that file must be that run. On 1
// and 2 ranks, from one consolidation (on 1 rank; the 2-rank shears start from its
// consolidated.restart).
void expect_resumes_are_the_same_run(const std::string& integrator, const std::string& d3) {
  const std::string name = "same_run_" + integrator;
  const std::string packing = generated_packing(name, 60, d3);
  const std::string out = work_dir(name);
  std::filesystem::remove_all(out);
  write_text(out + ".in", full_script());
  write_text(out + "_resume.in", resume_script());
  auto vars = same_run_vars(out, integrator);
  vars.push_back({"packing", packing});
  const auto full = run_driver(out + ".in", vars, 1, out + ".log", 300);
  ASSERT_EQ(full.exit_code, 0) << tail_of(full.output);
  ASSERT_NE(full.output.find("fdem/integrator: " + integrator), std::string::npos);

  // A shear of the consolidated sample into `dir` on `nprocs` ranks.
  const auto shear = [&](const std::string& dir, int nprocs, long every, const std::string& target) {
    std::filesystem::remove_all(dir);
    auto v = same_run_vars(dir, integrator);
    v.push_back({"resume", out + "/consolidated.restart"});
    for (auto& [k, val] : v) {
      if (k == "target_strain") val = target;
      if (k == "restart_every") val = std::to_string(every);
    }
    const auto r = run_driver(out + "_resume.in", v, nprocs, dir + ".log", 300);
    EXPECT_EQ(r.exit_code, 0) << tail_of(r.output);
    return steps_with_a_sphere_outside(dir + "/outside.txt");
  };
  for (int nprocs : {1, 2}) {
    const std::string base = nprocs == 1 ? out : out + "_np2";
    if (nprocs == 2) shear(base, 2, kSameRunRestartEvery, "0.004");
    const std::vector<long> steps = restart_steps(base);
    ASSERT_GE(steps.size(), 5u);
    expect_same_run_from(base, {steps[steps.size() / 2]}, integrator, nprocs,
                         steps_with_a_sphere_outside(base + "/outside.txt"), "0.004");
    if (integrator == "discs" || ::testing::Test::HasFailure()) continue;

    const std::string np = "_np" + std::to_string(nprocs);
    const std::set<long> outside = shear(out + "_no_files" + np, nprocs, 1000000000, "0.012");
    ASSERT_FALSE(outside.empty()) << "no sphere ever left the box: the test shows nothing of the wrap";
    const long first = *outside.begin();
    // The same shear to a few hundred steps after that step.
    const std::string no_files = out + "_no_files" + np + "/shear.csv";
    const auto rows = csv_rows(no_files);
    const auto after = rows.lower_bound(first + 400);
    ASSERT_NE(after, rows.end());
    const fdem::CsvTable t = read_output_csv(no_files);
    std::string target;
    for (std::size_t k = 0; k < t.rows.size(); ++k)
      if (static_cast<long>(t.at(k, "step")) == after->first) target = fmt_strain(t.at(k, "eps_a"));
    ASSERT_FALSE(target.empty());
    const std::string with_file = out + "_outside" + np;
    const std::set<long> outside_again = shear(with_file, nprocs, first, target);
    ASSERT_EQ(restart_steps(with_file), std::vector<long>{first});
    ASSERT_TRUE(outside_again.count(first)) << "the file of step " << first << " was not written with a sphere outside";
    expect_same_run_from(with_file, {first}, integrator, nprocs, outside_again, target, first);
  }
}

}  // namespace

TEST(PluginRestart, ResumedRigid2dShearIsTheSameRun) {
  expect_resumes_are_the_same_run("rigid2d", "0.12");
}

TEST(PluginRestart, ResumedMultisphereShearIsTheSameRun) {
  expect_resumes_are_the_same_run("multisphere", "0.12");
}

TEST(PluginRestart, ResumedDiscShearIsTheSameRun) {
  expect_resumes_are_the_same_run("discs", "0");
}

// ---- A resume is of the run its file records, from the file whole ----

namespace {

// A short rigid2d shear of 60 grains on 1 rank with a few restart files.
std::string sealed_shear(const std::string& name) {
  const std::string packing = generated_packing(name, 60, "0.12");
  const std::string out = work_dir(name);
  std::filesystem::remove_all(out);
  auto vars = same_run_vars(out, "rigid2d");
  vars.push_back({"packing", packing});
  const auto r = run_driver("input_scripts/in.biaxial", vars, 1, out + ".log", 300);
  EXPECT_EQ(r.exit_code, 0) << tail_of(r.output);
  return out;
}

// in.biaxial_resume from `restart` into `out` with the run's settings and `extra`.
fdem::test::RunResult resume_from(const std::string& restart, const std::string& out, int nprocs,
                                  const std::vector<std::pair<std::string, std::string>>& extra = {}) {
  std::filesystem::remove_all(out);
  auto vars = same_run_vars(out, "rigid2d");
  vars.push_back({"resume", restart});
  for (const auto& [k, v] : extra) {
    const auto same = std::find_if(vars.begin(), vars.end(), [&](const auto& p) { return p.first == k; });
    if (same != vars.end()) same->second = v;
    else vars.push_back({k, v});
  }
  return run_driver("input_scripts/in.biaxial_resume", vars, nprocs, out + ".log", 120);
}

void copy(const std::string& from, const std::string& to) {
  std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing);
}

}  // namespace

// A damaged restart file never reaches read_restart (which hung on an empty or a
// truncated file and read changed bytes as data): fdem/check_restart refuses it, naming
// the file and what is wrong, on 1 and 2 ranks, within seconds. consolidated.restart too.
TEST(PluginRestart, DamagedRestartIsRefusedNamingTheFile) {
  const std::string out = sealed_shear("damaged");
  ASSERT_FALSE(HasFailure());
  const std::vector<long> steps = restart_steps(out);
  ASSERT_GE(steps.size(), 2u);
  const std::string good = out + "/shear." + std::to_string(steps[1]) + ".restart";
  const std::string dir = work_dir("damaged_files");
  const std::string whole = slurp(good);
  ASSERT_GT(whole.size(), 10000u);
  const auto put = [&](const std::string& name, const std::string& content, bool with_seal,
                       const std::string& from = "") {
    const std::string path = dir + "/" + name;
    std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
    std::filesystem::remove(path + ".sum");
    if (with_seal) copy((from.empty() ? good : from) + ".sum", path + ".sum");
    return path;
  };
  std::string changed = whole;
  std::mt19937 rng(26);
  for (int k = 0; k < 64; ++k) changed[whole.size() / 2 + k] = static_cast<char>(rng() & 0xff);
  ASSERT_NE(changed, whole);
  const std::string consolidated = slurp(out + "/consolidated.restart");
  struct Case {
    std::string file, what;
    std::vector<int> ranks;
  };
  const std::vector<Case> cases = {
      {put("empty.restart", "", true), "is 0 bytes, its seal", {1, 2}},
      {put("empty_unsealed.restart", "", false), "has no seal", {1, 2}},
      {put("cut.restart", whole.substr(0, 1000), true), "the file is truncated", {1, 2}},
      {put("changed.restart", changed, true), "its contents were changed or damaged", {1, 2}},
      {put("unsealed.restart", whole, false), "has no seal", {1}},
      {put("consolidated_cut.restart", consolidated.substr(0, consolidated.size() / 2), true,
           out + "/consolidated.restart"), "the file is truncated", {1}},
  };
  for (const Case& c : cases)
    for (int np : c.ranks) {
      const auto r = resume_from(c.file, dir + "/out", np);
      EXPECT_NE(r.exit_code, 0) << c.file << " on " << np << " ranks was resumed";
      EXPECT_NE(r.exit_code, 124) << c.file << " on " << np << " ranks: the run hung";
      EXPECT_NE(r.output.find("fdem/check_restart: restart file " + c.file), std::string::npos)
          << np << " ranks: " << tail_of(r.output);
      EXPECT_NE(r.output.find(c.what), std::string::npos) << np << " ranks: " << tail_of(r.output);
      EXPECT_EQ(r.output.find("Reading restart file"), std::string::npos) << "read_restart ran on " << c.file;
    }
  // The whole file with its seal resumes.
  const auto ok = resume_from(put("whole.restart", whole, true), dir + "/out", 1);
  EXPECT_EQ(ok.exit_code, 0) << tail_of(ok.output);
  EXPECT_NE(ok.output.find("fdem/check_restart: " + dir + "/whole.restart is intact"), std::string::npos);
}

// A resume must be of the run the file records: a setting given with another value is
// refused naming it with both values (it mixed two runs in one shear.csv with exit 0),
// unless -var allow_changed_settings 1, which notes the change above shear.csv's header;
// a target strain below the one reached is refused naming both (it was LIGGGHTS's
// "Invalid run command N value").
TEST(PluginRestart, AResumeOfAnotherRunIsRefusedNamingTheSetting) {
  const std::string out = sealed_shear("changed_settings");
  ASSERT_FALSE(HasFailure());
  const std::vector<long> steps = restart_steps(out);
  ASSERT_GE(steps.size(), 3u);
  const long step = steps[steps.size() / 2];
  const std::string file = out + "/shear." + std::to_string(step) + ".restart";
  const std::string part = work_dir("changed_settings_resumed");
  for (const auto& [name, value, recorded] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"strain_rate", "5", "1.0"}, {"mu_shear", "0.1", "0.5"}, {"kn", "5e8", "4e8"}}) {
    const auto r = resume_from(file, part, 1, {{name, value}});
    EXPECT_NE(r.exit_code, 0) << name << " " << value << " was accepted";
    EXPECT_NE(r.output.find("setting " + name + ": the restart file records " + recorded + ", given " + value),
              std::string::npos) << tail_of(r.output);
    EXPECT_FALSE(std::filesystem::exists(part + "/shear.csv")) << name;
  }
  // The same values in other words are the same run.
  const auto same = resume_from(file, part, 1, {{"strain_rate", "1"}, {"mu_shear", "5e-1"}});
  EXPECT_EQ(same.exit_code, 0) << tail_of(same.output);

  const auto allowed = resume_from(file, part, 1, {{"mu_shear", "0.1"}, {"allow_changed_settings", "1"}});
  ASSERT_EQ(allowed.exit_code, 0) << tail_of(allowed.output);
  const auto lines = lines_of(part + "/shear.csv");
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(lines[0], "# changed on resuming at step " + std::to_string(step) +
                          ": setting mu_shear: the restart file records 0.5, given 0.1");
  EXPECT_EQ(lines[1].rfind("step,time,", 0), 0u) << lines[1];

  const fdem::CsvTable t = read_output_csv(out + "/shear.csv");
  double eps = 0.0;
  for (std::size_t k = 0; k < t.rows.size(); ++k)
    if (static_cast<long>(t.at(k, "step")) <= step) eps = t.at(k, "eps_a");
  ASSERT_GT(eps, 0.0);
  const auto below = resume_from(file, part, 1, {{"target_strain", "0.0001"}});
  EXPECT_NE(below.exit_code, 0);
  EXPECT_NE(below.output.find("target_strain 0.0001 is below the restart's eps_a "), std::string::npos)
      << tail_of(below.output);
}
