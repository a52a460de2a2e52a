// In-run compute fdem/micro (shear.csv) against fdem_reduce on the dumps of the same run,
// and the rank independence of the computes, on a small dimer packing (C's test packing).
// LIGGGHTS runs of a few seconds each: labelled "long".
#include "test_packing.h"

#include "../core/temp_dir.h"
#include "core/csv_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Table = std::map<long long, std::map<std::string, double>>;  // step → column → value

// A CSV the run or fdem_reduce writes, by its column "step".
Table rows_by_step(const fs::path& path) {
  fdem::CsvReadOptions opt;
  opt.allow_non_finite = true;  // a quantity may be undefined at a step
  const fdem::CsvTable t = fdem::read_csv_table(path.string(), opt);
  const std::size_t step = t.column("step");
  Table table;
  for (const auto& row : t.rows)
    for (std::size_t k = 0; k < row.size(); ++k) table[static_cast<long long>(row[step])][t.header[k]] = row[k];
  return table;
}

int run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;
  return rc;
}

std::string mpirun(int np) {
  return "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(np) + " '" +
         FDEM_DRIVER + "'";
}

// A short biaxial run of the 64-grain dimer packing with dumps at every output row, in a
// folder of its own.
struct BiaxialRun : fdem::test::TempDir {
  explicit BiaxialRun(int np) : TempDir("in_run_np" + std::to_string(np)) {
    fdem::test::DimerLattice lattice;
    lattice.nx = lattice.ny = 8;
    lattice.seed = 3;
    fdem::test::write_dimer_packing((path / "pack").string(), lattice);
    const std::string scripts = std::string(FDEM_SOURCE_DIR) + "/input_scripts";
    run("cd '" + path.string() + "' && " + mpirun(np) + " -in '" + scripts +
        "/in.biaxial' -var scripts '" + scripts +
        "' -var packing pack -var out out -var target_strain 0.003 -var output_every 100 "
        "-var dump_every 100 -var thermo_every 100000 > log.txt 2>&1");
  }
};

const std::vector<std::string> kMicroColumns = {
    "coordination", "a_c", "theta_c", "a_n", "theta_n", "a_t", "theta_t", "sff_q_over_p",
    "m_b", "rotation_mobility", "mechanical_coordination", "n_rattlers",
    "multi_contact_pair_fraction", "f0", "m_b_bounded", "n_contacts"};

void expect_in_run_equals_offline(const fs::path& dir) {
  run("'" + std::string(FDEM_REDUCE) + "' '" + (dir / "out/dumps").string() + "' -o '" +
      (dir / "reduced").string() + "' > '" + (dir / "reduce.log").string() + "' 2>&1");
  const Table in_run = rows_by_step(dir / "out/shear.csv");
  const Table offline = rows_by_step(dir / "reduced/micro.csv");
  std::size_t compared = 0;
  for (const auto& [step, row] : in_run) {
    const auto off = offline.find(step);
    // fdem/csv also writes the state the run ends in, which is off the dump interval.
    if (off == offline.end() && step == in_run.rbegin()->first) continue;
    ASSERT_NE(off, offline.end()) << "no dump for shear.csv step " << step;
    for (const std::string& col : kMicroColumns) {
      const double a = row.at(col), b = off->second.at(col);
      // shear.csv has 10 significant digits (rounding ≤ 5e-10 relative).
      EXPECT_LE(std::abs(a - b), 1e-9 * std::max(std::abs(a), std::abs(b)))
          << col << " at step " << step << ": in-run " << a << " offline " << b;
    }
    ++compared;
  }
  ASSERT_GE(compared, 10u);
  EXPECT_GT(in_run.rbegin()->second.at("rotation_mobility"), 0.0);
  EXPECT_GT(in_run.rbegin()->second.at("n_contacts"), 100.0);
}

}  // namespace

TEST(InRunEqualsOffline, OneRank) { expect_in_run_equals_offline(BiaxialRun(1).path); }

TEST(InRunEqualsOffline, TwoRanks) { expect_in_run_equals_offline(BiaxialRun(2).path); }

TEST(InRunEqualsOffline, SameStateGivesSameContactNetworkOnOneAndTwoRanks) {
  const BiaxialRun biaxial(1);
  const fs::path base = biaxial.path;
  const fs::path restart = base / "out/consolidated.restart";
  ASSERT_TRUE(fs::exists(restart));
  const std::string scripts = std::string(FDEM_SOURCE_DIR) + "/input_scripts";
  {
    std::ofstream in(base / "in.same_state");
    in << "include ${scripts}/in.fdem_defaults\natom_modify map array\n"
          "read_restart ${resume}\nnewton off\ninclude ${scripts}/in.fdem_contact_model\n"
          "fix rot all fdem/rotation 1\n"
          "fix mdump all fdem/dump 1 ${out} rotation rot\nrun 0\n";
  }
  for (int np : {1, 2})
    run("cd '" + base.string() + "' && " + mpirun(np) + " -in in.same_state -var scripts '" +
        scripts + "' -var resume out/consolidated.restart -var out same" + std::to_string(np) +
        " > same" + std::to_string(np) + ".log 2>&1 && '" + FDEM_REDUCE + "' same" +
        std::to_string(np) + " -o red" + std::to_string(np) + " > /dev/null");
  const Table one = rows_by_step(base / "red1/micro.csv"), two = rows_by_step(base / "red2/micro.csv");
  ASSERT_EQ(one.size(), 1u);
  ASSERT_EQ(two.size(), 1u);
  const auto& a = one.begin()->second;
  const auto& b = two.begin()->second;
  // The contact network does not depend on the decomposition: counts are equal. Normals
  // agree to rounding only (a sphere's position on 2 ranks may come from a periodic image,
  // x ± L, measured: 1e-15), so the fabric to 1e-12.
  for (const char* col : {"n_contacts", "coordination", "mechanical_coordination", "n_rattlers",
                          "multi_contact_pair_fraction"})
    EXPECT_EQ(a.at(col), b.at(col)) << col;
  for (const char* col : {"a_c", "theta_c"})
    EXPECT_NEAR(a.at(col), b.at(col), 1e-12 * std::max(1.0, std::abs(a.at(col)))) << col;
  // Contact forces as gathered differ slightly between decompositions after a restart
  // (reported to the plugin's contact gatherer): force-based columns to 1e-5.
  for (const char* col : {"a_n", "f0", "sff_q_over_p", "p_lw", "q_lw"})
    EXPECT_NEAR(a.at(col), b.at(col), 1e-5 * std::abs(a.at(col))) << col;
}
