// The loading paths of in.biaxial (-var loading, docs/loading_paths.md) on the dimer
// packing of the plugin tests: the drained loading is the former shear command, bit for
// bit; the undrained one keeps the area and prints its markers; the cyclic one runs its
// cycles drained and undrained; a resume of another loading is refused, naming it.
#include "run_helpers.h"
#include "test_packing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace {

using fdem::test::read_output_csv;
using fdem::test::run_driver;
using fdem::test::slurp;
using fdem::test::work_dir;
using Vars = std::vector<std::pair<std::string, std::string>>;

std::string packing() {
  const std::string dir = work_dir("loading_packing");
  fdem::test::write_dimer_packing(dir, fdem::test::DimerLattice{});
  return dir;
}

// in.biaxial (the scripts of `scripts`) to eps_a = 0.004 with `extra` settings.
fdem::test::RunResult biaxial(const std::string& name, const std::string& scripts, const Vars& extra) {
  const std::string out = work_dir("loading_" + name);
  std::filesystem::remove_all(out);
  Vars vars = {{"packing", packing()}, {"out", out}, {"scripts", scripts}, {"target_strain", "0.004"},
               {"output_every", "200"}, {"thermo_every", "2000"}, {"restart_every", "1000"}};
  vars.insert(vars.end(), extra.begin(), extra.end());
  return run_driver(scripts + "/in.biaxial", vars, 1, out + ".log");
}

void expect_ok(const fdem::test::RunResult& r) {
  ASSERT_EQ(r.exit_code, 0) << r.output.substr(r.output.size() > 4000 ? r.output.size() - 4000 : 0);
  ASSERT_EQ(r.output.find("ERROR"), std::string::npos) << r.output;
}

void replace(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "in.fdem_shear no longer holds: " << from;
  text.replace(at, from.size(), to);
}

double column_max_abs(const fdem::CsvTable& t, const std::string& name) {
  double m = 0.0;
  for (const auto& row : t.rows) m = std::max(m, std::fabs(row.at(t.column(name))));
  return m;
}

// The shear restart file of the earliest step in `dir`.
std::string first_shear_restart(const std::string& dir) {
  std::string first;
  long first_step = -1;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    if (f.rfind("shear.", 0) != 0 || f.size() < 8 || f.substr(f.size() - 8) != ".restart") continue;
    const long step = std::stol(f.substr(6));
    if (first_step < 0 || step < first_step) first_step = step, first = e.path().string();
  }
  return first;
}

}  // namespace

// The scripts with in.fdem_shear's fix command and step count as they were before the
// loading paths (the axes and the steps written out, no loading include) give the bytes
// of the default run: shear.csv and every restart file.
TEST(PluginLoading, DrainedLoadingIsTheFormerShearCommand) {
  const std::string former = work_dir("loading_former_scripts");
  std::filesystem::remove_all(former);
  std::filesystem::copy(FDEM_SOURCE_DIR "/input_scripts", former);
  std::string shear = slurp(former + "/in.fdem_shear");
  ASSERT_NO_FATAL_FAILURE(replace(shear, "include ${scripts}/in.fdem_loading_${loading}\n", ""));
  ASSERT_NO_FATAL_FAILURE(replace(shear, "x ${x_mode} ${x_value} &\n    y ${y_mode} ${y_value} ${y_amplitude} "
                                  "${y_cycles} ${y_cycles_file} &", "x stress ${pressure} y erate ${y_rate} &"));
  ASSERT_NO_FATAL_FAILURE(replace(shear, "dt ${dt} ${loading_setting} ${loading_value}\n", "dt ${dt}\n"));
  ASSERT_NO_FATAL_FAILURE(replace(shear, "variable shear_steps equal ${loading_steps}",
                                  "variable shear_steps equal round((ln(1-${target_strain})-ln(1-${eps_now}))/"
                                  "ln(1-${strain_rate}*dt))"));
  fdem::test::write_text(former + "/in.fdem_shear", shear);
  ASSERT_NO_FATAL_FAILURE(expect_ok(biaxial("drained", FDEM_SOURCE_DIR "/input_scripts", {})));
  ASSERT_NO_FATAL_FAILURE(expect_ok(biaxial("former", former, {})));
  const std::string now = work_dir("loading_drained"), was = work_dir("loading_former");
  int restarts = 0;
  for (const auto& e : std::filesystem::directory_iterator(was)) {
    const std::string f = e.path().filename().string();
    if (f != "shear.csv" && f.find(".restart") == std::string::npos) continue;
    restarts += f.find("shear.") == 0 && f.find(".restart") != std::string::npos;
    EXPECT_EQ(slurp(now + "/" + f), slurp(was + "/" + f)) << f << " differs from the former command's";
  }
  EXPECT_GE(restarts, 2);
}

TEST(PluginLoading, UndrainedShearKeepsTheAreaAndResumesOnlyUndrained) {
  const auto r = biaxial("undrained", FDEM_SOURCE_DIR "/input_scripts", {{"loading", "undrained"}});
  ASSERT_NO_FATAL_FAILURE(expect_ok(r));
  const fdem::CsvTable t = read_output_csv(work_dir("loading_undrained") + "/shear.csv");
  ASSERT_GT(t.rows.size(), 10u);
  EXPECT_LT(column_max_abs(t, "eps_v"), 1e-9);
  EXPECT_NEAR(t.rows.back().at(t.column("eps_a")), 0.004, 1e-4);
  EXPECT_NE(r.output.find("fdem: undrained path: phase transformation "), std::string::npos) << r.output;
  // Its restart files record the loading: a drained resume of one is refused, naming it.
  const std::string restart = first_shear_restart(work_dir("loading_undrained"));
  ASSERT_FALSE(restart.empty());
  const std::string out = work_dir("loading_undrained_resumed");
  const auto drained = run_driver("input_scripts/in.biaxial_resume",
                                  {{"resume", restart}, {"out", out}, {"target_strain", "0.004"}}, 1, out + ".log");
  EXPECT_NE(drained.exit_code, 0);
  EXPECT_NE(drained.output.find("setting loading: the restart file records undrained, this run gives none"),
            std::string::npos) << drained.output;
  const auto undrained = run_driver("input_scripts/in.biaxial_resume",
                                    {{"resume", restart}, {"out", out}, {"target_strain", "0.004"},
                                     {"output_every", "200"}, {"loading", "undrained"}}, 1, out + ".log");
  ASSERT_NO_FATAL_FAILURE(expect_ok(undrained));
  EXPECT_LT(column_max_abs(read_output_csv(out + "/shear.csv"), "eps_v"), 1e-9);
}

TEST(PluginLoading, CyclicLoadingRunsItsCyclesDrainedAndUndrained) {
  for (const char* drainage : {"undrained", "drained"}) {
    const std::string name = std::string("cyclic_") + drainage;
    const auto r = biaxial(name, FDEM_SOURCE_DIR "/input_scripts",
                           {{"loading", "cyclic"}, {"cyclic_drainage", drainage}, {"cyclic_cycles", "2"},
                            {"cyclic_amplitude", "0.001"}});
    ASSERT_NO_FATAL_FAILURE(expect_ok(r));
    const fdem::CsvTable c = read_output_csv(work_dir("loading_" + name) + "/cycles.csv");
    ASSERT_EQ(c.rows.size(), 2u) << drainage;
    EXPECT_NE(r.output.find("fdem: cycle 2 of 2 at step"), std::string::npos) << r.output;
    for (const auto& row : c.rows) {
      EXPECT_NEAR(row.at(c.column("eps_a_max")), 0.001, 1e-5) << drainage;
      EXPECT_NEAR(row.at(c.column("eps_a_min")), -0.001, 1e-5) << drainage;
      EXPECT_GT(row.at(c.column("damping_ratio")), 0.0) << drainage << ": a granular loop dissipates";
      EXPECT_GT(row.at(c.column("q_max")), 0.0) << drainage;
      EXPECT_LT(row.at(c.column("q_min")), 0.0) << drainage;
    }
    const fdem::CsvTable s = read_output_csv(work_dir("loading_" + name) + "/shear.csv");
    EXPECT_LT(std::fabs(s.rows.back().at(s.column("eps_a"))), 1e-5) << drainage << ": held at 0 after the cycles";
    if (std::string(drainage) == "undrained") EXPECT_LT(column_max_abs(c, "eps_v"), 1e-9);
  }
  // A cycle's loop is not in the restart record: the resume is refused.
  const std::string out = work_dir("loading_cyclic_resumed");
  const auto resumed = run_driver("input_scripts/in.biaxial_resume",
                                  {{"resume", first_shear_restart(work_dir("loading_cyclic_drained"))},
                                   {"out", out}, {"loading", "cyclic"}, {"cyclic_drainage", "drained"},
                                   {"cyclic_cycles", "2"}, {"cyclic_amplitude", "0.001"}}, 1, out + ".log");
  EXPECT_NE(resumed.exit_code, 0);
  EXPECT_NE(resumed.output.find("y cyclic does not resume from a restart file"), std::string::npos) << resumed.output;
}
