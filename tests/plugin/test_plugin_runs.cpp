// Integration tests of liggghts_fdem on small dimer-lattice packings (test_packing.h).
// The cases share one consolidated sample: PluginMain.ConsolidateAndShear runs the
// project's input_scripts/in.biaxial (CTest fixture "plugin_main"); the others resume
// from its restart files. All runs are on 1 or 2 MPI ranks of this machine.
#include "integrator_runs.h"
#include "run_helpers.h"
#include "test_packing.h"

#include "core/packing_reader.h"
#include "postproc/study/solver_log.h"
#include "core/periodic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include <sys/wait.h>

namespace {

using fdem::CsvTable;
using fdem::test::read_output_csv;
using fdem::test::run_driver;
using fdem::test::slurp;
using fdem::test::work_dir;

const std::string kScripts = "input_scripts";
constexpr double kPressure = 1e6;
const std::string kShearStrain = "0.004";
const std::string kStrainRate = "0.5";  // 1/s, in.fdem_defaults' value, given explicitly
constexpr int kOutputEvery = 200;

// Common -var settings of the test runs: a small strain and frequent output.
std::vector<std::pair<std::string, std::string>> base_vars(const std::string& out) {
  return {{"out", out}, {"target_strain", kShearStrain}, {"strain_rate", kStrainRate},
          {"output_every", std::to_string(kOutputEvery)}, {"thermo_every", "2000"}, {"restart_every", "1000"}};
}

std::string main_dir() { return work_dir("main"); }

// Written anew by every case (same bytes each time), so that a folder left by an older
// build, in an older format, is never used.
std::string packing_dir() {
  const std::string dir = work_dir("packing");
  fdem::test::write_dimer_packing(dir, fdem::test::DimerLattice{});
  return dir;
}

void expect_ok(const fdem::test::RunResult& r) {
  ASSERT_EQ(r.exit_code, 0) << r.output.substr(r.output.size() > 4000 ? r.output.size() - 4000 : 0);
  EXPECT_EQ(r.output.find("ERROR"), std::string::npos) << r.output;
}

// Time step the main run printed, to resume from consolidated.restart with the same
// step: read as the batch runner reads it (postproc/study/solver_log.h).
std::string main_dt() {
  const std::string log = slurp(main_dir() + "/log");
  const auto dt = fdem::study::find_time_step(log, main_dir() + "/log");
  return dt ? dt->text : "";
}

// The header fix fdem/csv writes for input_scripts/in.fdem_shear, in its order.
const std::vector<std::string> kShearColumns = {
    "step", "time", "eps_a", "eps_v", "sxx", "syy", "sxy", "p", "q", "q_over_p", "inertial_number",
    "n_contacts", "unbalanced_ratio", "coordination", "a_c", "theta_c", "a_n", "theta_n", "a_t", "theta_t",
    "sff_q_over_p", "m_b", "rotation_mobility", "mechanical_coordination", "n_rattlers",
    "multi_contact_pair_fraction", "f0", "m_b_bounded", "psi6_local", "psi6_global"};

// fix fdem/csv writes 10 significant digits ({:.10g}): each value read back carries a
// relative rounding error of at most 5e-10, so an identity between k columns holds to
// about k·5e-10; the tolerances below are small multiples of it, counted from the values
// each identity combines (not fitted to a run).
constexpr double kCsvRounding = 5e-10;

// Every column of the main run's shear.csv, by name, against what it must be: the
// definitions that tie columns together (docs/compute_fdem_stress.md,
// docs/compute_fdem_micro.md), the strain control of fix fdem/biaxial, and the ranges of
// the micromechanics. `dt` is the run's time step, `n_grains` the bodies of the packing.
// sigma_xx, held by the servo, is checked by the caller.
void expect_physical_shear_columns(const CsvTable& s, double dt, int n_grains) {
  const double rate = std::stod(kStrainRate);
  const std::size_t n = s.rows.size();
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < s.header.size(); ++j)
      EXPECT_TRUE(std::isfinite(s.rows[k][j])) << s.header[j] << " in row " << k;

  // The first row is the start of shear (consolidation ends on a multiple of the output
  // interval): no strain and no rotation yet.
  EXPECT_EQ(s.at(0, "eps_a"), 0.0);
  EXPECT_EQ(s.at(0, "eps_v"), 0.0);
  EXPECT_EQ(s.at(0, "rotation_mobility"), 0.0);
  const double step0 = s.at(0, "step"), time0 = s.at(0, "time");
  // I = |erate| d sqrt(rho / p) with erate, d and rho fixed during shear: I sqrt(p) is constant.
  const double i_sqrt_p0 = s.at(0, "inertial_number") * std::sqrt(s.at(0, "p"));

  for (std::size_t k = 0; k < n; ++k) {
    const auto v = [&](const char* col) { return s.at(k, col); };
    const std::string row = " in row " + std::to_string(k);
    // Rows every output interval; the last one where the shear ends (post_run).
    if (k > 0) {
      const double dstep = v("step") - s.at(k - 1, "step");
      if (k + 1 < n) {
        EXPECT_EQ(dstep, kOutputEvery) << row;
      } else {
        EXPECT_TRUE(dstep > 0 && dstep <= kOutputEvery) << dstep << row;
      }
    }
    const double steps = v("step") - step0;
    EXPECT_NEAR(v("time") - time0, steps * dt, 2 * kCsvRounding * v("time")) << "time" << row;
    // Strain control: Ly shrinks by (1 - rate dt) per step, eps_a = 1 - Ly / Ly0.
    const double log_ly = steps * std::log1p(-rate * dt);
    EXPECT_NEAR(std::log1p(-v("eps_a")), log_ly, 2 * kCsvRounding * std::fabs(log_ly)) << "eps_a" << row;

    // Stress invariants of the 2D tensor (compute fdem/stress): p = (s1 + s2) / 2 and
    // q = (s1 - s2) / 2 from sxx, syy, sxy. q is compared on the scale of p: at the start
    // of shear it is a small difference of two ~1 MPa values, whose roundings are ~5e-10 p.
    const double sxx = v("sxx"), syy = v("syy"), sxy = v("sxy"), p = v("p"), q = v("q");
    EXPECT_GT(p, 0.0) << row;
    EXPECT_NEAR(p, 0.5 * (sxx + syy), 2 * kCsvRounding * p) << "p" << row;
    EXPECT_NEAR(q, std::hypot(0.5 * (sxx - syy), sxy), 2 * kCsvRounding * p) << "q" << row;
    EXPECT_NEAR(v("q_over_p"), q / p, 4 * kCsvRounding * v("q_over_p")) << "q_over_p" << row;
    EXPECT_GT(v("inertial_number"), 0.0) << row;
    EXPECT_LT(v("inertial_number"), 1e-3) << row;  // quasi-static
    EXPECT_NEAR(v("inertial_number") * std::sqrt(p), i_sqrt_p0, 4 * kCsvRounding * i_sqrt_p0)
        << "inertial_number" << row;
    EXPECT_GE(v("unbalanced_ratio"), 0.0) << row;
    EXPECT_LT(v("unbalanced_ratio"), 0.01) << row;  // near equilibrium, as at consolidation

    // Contacts and coordination: Z = 2 N_c / N_p, Z_m = Z when there is no rattler.
    const double nc = v("n_contacts"), z = v("coordination"), rattlers = v("n_rattlers");
    EXPECT_EQ(nc, std::round(nc)) << row;
    EXPECT_GT(nc, 0.0) << row;
    EXPECT_GT(z, 0.0) << row;
    EXPECT_NEAR(z, 2.0 * nc / n_grains, 2 * kCsvRounding * z) << "coordination" << row;
    EXPECT_EQ(rattlers, std::round(rattlers)) << row;
    EXPECT_GE(rattlers, 0.0) << row;
    EXPECT_LT(rattlers, n_grains) << row;
    EXPECT_GT(v("mechanical_coordination"), 0.0) << row;
    if (rattlers == 0) {
      EXPECT_NEAR(v("mechanical_coordination"), z, 2 * kCsvRounding * z) << row;
    }
    EXPECT_GE(v("multi_contact_pair_fraction"), 0.0) << row;
    EXPECT_LE(v("multi_contact_pair_fraction"), 1.0) << row;

    // Anisotropies and their directions, axial angles in (-pi/2, pi/2].
    const double a_c = v("a_c"), a_n = v("a_n"), a_t = v("a_t");
    EXPECT_GE(a_c, 0.0) << row;
    EXPECT_LT(a_c, 1.0) << row;  // the force estimators assume a_c < 1
    EXPECT_GE(a_n, 0.0) << row;
    EXPECT_GE(a_t, 0.0) << row;
    for (const char* col : {"theta_c", "theta_n", "theta_t"}) {
      EXPECT_GT(v(col), -M_PI / 2 - 1e-9) << col << row;
      EXPECT_LE(v(col), M_PI / 2 + 1e-9) << col << row;
    }
    EXPECT_NEAR(v("sff_q_over_p"), 0.5 * (a_c + a_n + a_t), 4 * kCsvRounding * v("sff_q_over_p"))
        << "sff_q_over_p" << row;
    EXPECT_GT(v("f0"), 0.0) << row;

    // Blocking moment: |sum r.f_n| <= sum |r||f_n| per body, so the bounded form is at
    // most the paper's, and in [0, 1].
    EXPECT_GE(v("m_b_bounded"), 0.0) << row;
    EXPECT_LE(v("m_b_bounded"), 1.0) << row;
    EXPECT_LE(v("m_b_bounded"), v("m_b") * (1 + 2 * kCsvRounding)) << row;
    EXPECT_GE(v("rotation_mobility"), 0.0) << row;
    // Bond order: a packing of irregular grains is no crystal (docs/method.md, section 15).
    EXPECT_GT(v("psi6_local"), 0.0) << row;
    EXPECT_LT(v("psi6_local"), 0.9) << row;
    EXPECT_GE(v("psi6_global"), 0.0) << row;
    EXPECT_LE(v("psi6_global"), 1.0) << row;
  }
}

TEST(PluginMain, ConsolidateAndShear) {
  std::filesystem::remove_all(main_dir());
  auto vars = base_vars(main_dir());
  vars.push_back({"packing", packing_dir()});
  const auto r = run_driver(kScripts + "/in.biaxial", vars, 2, main_dir() + "/log");
  expect_ok(r);

  // Consolidation: 1 MPa ± 0.5 % on both axes, small unbalanced force, both reported.
  const CsvTable c = read_output_csv(main_dir() + "/consolidation.csv");
  ASSERT_GT(c.rows.size(), 2u);
  const std::size_t last = c.rows.size() - 1;
  EXPECT_NEAR(c.at(last, "sxx"), kPressure, 0.005 * kPressure);
  EXPECT_NEAR(c.at(last, "syy"), kPressure, 0.005 * kPressure);
  EXPECT_NEAR(c.at(last, "p"), kPressure, 0.005 * kPressure);
  EXPECT_LT(c.at(last, "unbalanced_ratio"), 0.01);
  EXPECT_GT(c.at(last, "n_contacts"), 100);
  EXPECT_NE(r.output.find("fdem: consolidated"), std::string::npos);

  // Shear: sigma_xx held within 1 % of 1 MPa, axial strain reached, strength builds up.
  const CsvTable s = read_output_csv(main_dir() + "/shear.csv");
  ASSERT_GT(s.rows.size(), 5u);
  ASSERT_EQ(s.header, kShearColumns);
  for (const auto& row : s.rows) ASSERT_EQ(row.size(), kShearColumns.size());
  const std::string dt = main_dt();
  ASSERT_FALSE(dt.empty()) << "no time step in " << main_dir() << "/log";
  const fdem::test::DimerLattice lattice;
  expect_physical_shear_columns(s, std::stod(dt), lattice.nx * lattice.ny);
  double max_err = 0.0;
  for (std::size_t k = 0; k < s.rows.size(); ++k)
    max_err = std::max(max_err, std::fabs(s.at(k, "sxx") / kPressure - 1.0));
  EXPECT_LT(max_err, 0.01);
  const std::size_t end = s.rows.size() - 1;
  EXPECT_NEAR(s.at(end, "eps_a"), std::stod(kShearStrain), 1e-4);
  EXPECT_GT(s.at(end, "syy"), 1.5 * kPressure);
  EXPECT_GT(s.at(end, "q_over_p"), 0.2);
  EXPECT_GT(s.at(end, "inertial_number"), 0.0);
  EXPECT_LT(s.at(end, "inertial_number"), 1e-3);
  EXPECT_TRUE(std::filesystem::exists(main_dir() + "/consolidated.restart"));
}

// Resumes a shear from a restart of the main run into `out`, with the time step the
// restart file's record restores (no -var dt, as the batch runner resumes).
fdem::test::RunResult resume(const std::string& restart, const std::string& out, int nprocs,
                             std::vector<std::pair<std::string, std::string>> extra = {}) {
  std::filesystem::remove_all(out);
  auto vars = base_vars(out);
  vars.push_back({"resume", restart});
  for (auto& e : extra) vars.push_back(e);
  return run_driver(kScripts + "/in.biaxial_resume", vars, nprocs, out + ".log");
}

TEST(PluginShear, FrictionlessShearIsMuchWeaker) {
  const std::string out = work_dir("mu0");
  const auto r = resume(main_dir() + "/consolidated.restart", out, 2, {{"mu_shear", "0"}});
  expect_ok(r);
  const CsvTable s0 = read_output_csv(out + "/shear.csv"), s5 = read_output_csv(main_dir() + "/shear.csv");
  const double qp0 = s0.rows.back()[s0.column("q_over_p")];
  const double qp5 = s5.rows.back()[s5.column("q_over_p")];
  std::printf("q/p at the end: mu = 0: %.4g, mu = 0.5: %.4g\n", qp0, qp5);
  EXPECT_LT(qp0, 0.6 * qp5) << "mu = 0: " << qp0 << ", mu = 0.5: " << qp5;
}

// The same shear on 1 rank (resumed from the consolidated sample) and on 2 ranks (the
// main run): DEM is chaotic, so the curves agree to a tolerance, not bit for bit. The
// time column continues the consolidation's in both (in.biaxial_resume hands the
// consolidation's record of it to the new shear).
TEST(PluginShear, SameCurveOnOneAndTwoRanks) {
  const std::string out = work_dir("np1");
  const auto r = resume(main_dir() + "/consolidated.restart", out, 1);
  expect_ok(r);
  const CsvTable a = read_output_csv(out + "/shear.csv"), b = read_output_csv(main_dir() + "/shear.csv");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  double dqp = 0.0, dsyy = 0.0;
  for (std::size_t k = 0; k < a.rows.size(); ++k) {
    EXPECT_EQ(a.at(k, "step"), b.at(k, "step"));
    EXPECT_NEAR(a.at(k, "time"), b.at(k, "time"), 1e-9 * std::fabs(b.at(k, "time")))
        << "step " << b.at(k, "step");
    dqp = std::max(dqp, std::fabs(a.at(k, "q_over_p") - b.at(k, "q_over_p")));
    dsyy = std::max(dsyy, std::fabs(a.at(k, "syy") - b.at(k, "syy")) / kPressure);
  }
  RecordProperty("max_delta_q_over_p", std::to_string(dqp));
  std::printf("1 vs 2 ranks: max |d(q/p)| %.3g, max |d(syy)|/p0 %.3g\n", dqp, dsyy);
  EXPECT_LT(dqp, 0.02);
  EXPECT_LT(dsyy, 0.02);
}

// Resuming the shear from its restart file in the middle continues the same curve.
TEST(PluginRestart, ResumedShearContinuesTheCurve) {
  const CsvTable full = read_output_csv(main_dir() + "/shear.csv");
  const long first = static_cast<long>(full.at(0, "step"));
  long restart_step = -1;
  for (std::size_t k = 0; k < full.rows.size(); ++k) {
    const long st = static_cast<long>(full.at(k, "step"));
    if (st > first && st % 1000 == 0 &&
        std::filesystem::exists(main_dir() + "/shear." + std::to_string(st) + ".restart")) {
      restart_step = st;
      break;
    }
  }
  ASSERT_GT(restart_step, 0) << "no shear restart file in " << main_dir();
  const std::string out = work_dir("resumed");
  const auto r = resume(main_dir() + "/shear." + std::to_string(restart_step) + ".restart",
                        out, 2);
  expect_ok(r);
  const CsvTable part = read_output_csv(out + "/shear.csv");
  ASSERT_GT(part.rows.size(), 2u);
  std::map<long, std::size_t> row_of_step;
  for (std::size_t k = 0; k < full.rows.size(); ++k)
    row_of_step[static_cast<long>(full.at(k, "step"))] = k;
  double worst = 0.0;
  for (std::size_t k = 0; k < part.rows.size(); ++k) {
    const long st = static_cast<long>(part.at(k, "step"));
    ASSERT_TRUE(row_of_step.count(st)) << "step " << st << " not in the full run";
    const std::size_t j = row_of_step[st];
    for (const char* col : {"time", "eps_a", "sxx", "syy", "q_over_p"}) {
      const double ref = full.at(j, col), v = part.at(k, col);
      worst = std::max(worst, std::fabs(v - ref) / std::max(std::fabs(ref), 1e-3));
    }
  }
  EXPECT_EQ(part.rows.back()[part.column("step")], full.rows.back()[full.column("step")]);
  // The resumed run is the same run (docs/reliability.md, "DEM runs"): at the step of a
  // restart file the interrupted run re-neighbours as the resumed run's setup does, the
  // file holds the body forces, the streaming velocities, the servo, the rotation
  // reference, and the resume gets the writer's processor grid. Every row equal to the
  // CSV's 10 digits (bit for bit: PluginRestart.Resumed*IsTheSameRun); was 1e-8 relative
  // at best, rotation_mobility restarting from 0.
  RecordProperty("worst_relative_difference", std::to_string(worst));
  std::printf("resumed vs uninterrupted: worst relative difference %.3g\n", worst);
  EXPECT_EQ(worst, 0.0);
  for (std::size_t k = 0; k < part.rows.size(); ++k) {
    const auto& ref = full.rows[row_of_step[static_cast<long>(part.at(k, "step"))]];
    ASSERT_EQ(part.rows[k].size(), ref.size());
    for (std::size_t c = 0; c < ref.size(); ++c)
      if (!(std::isnan(ref[c]) && std::isnan(part.rows[k][c])))
        EXPECT_EQ(part.rows[k][c], ref[c]) << full.header[c] << " at step " << part.at(k, "step");
  }
}

// compute fdem/stress against an offline reduction of a stock `compute pair/gran/local`
// dump: branch vectors from the dimer centroids (midpoints of each body's two spheres).
TEST(PluginStress, EqualsOfflineReductionOfStockContactDump) {
  const std::string out = work_dir("stress");
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  const std::string script = out + "/in.stress";
  fdem::test::write_text(script, R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
newton off
atom_modify map array
read_restart ${resume}
# The stock compute must exist before the restarted fixes are restored.
compute pgl all pair/gran/local pos id force
include ${scripts}/in.fdem_contact_model
timestep ${dt}
compute s all fdem/stress
fix damp all fdem/damping alpha 0.7
variable lx equal lx
variable ly equal ly
fix csv all fdem/csv 100 ${out}/stress.csv step step sxx c_s[1] syy c_s[2] sxy c_s[3] lx v_lx ly v_ly
dump dc all local 100 ${out}/contacts.dump c_pgl[1] c_pgl[2] c_pgl[3] c_pgl[4] c_pgl[5] c_pgl[6] c_pgl[7] c_pgl[8] c_pgl[9] c_pgl[10] c_pgl[11] c_pgl[12]
dump_modify dc format "%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g"
dump da all custom 100 ${out}/atoms.dump id x y
dump_modify da format "%d %.17g %.17g"
run 300
)");
  const auto r = run_driver(script,
                            {{"resume", main_dir() + "/consolidated.restart"}, {"dt", main_dt()},
                             {"out", out}},
                            2, out + "/log");
  expect_ok(r);
  const auto contacts = fdem::test::read_dump(out + "/contacts.dump");
  const auto atoms = fdem::test::read_dump(out + "/atoms.dump");
  const CsvTable csv = read_output_csv(out + "/stress.csv");
  ASSERT_EQ(contacts.size(), atoms.size());
  int compared = 0;
  for (std::size_t s = 0; s < contacts.size(); ++s) {
    const auto& cd = contacts[s];
    std::size_t k = 0;
    while (k < csv.rows.size() && csv.at(k, "step") != cd.step) ++k;
    ASSERT_LT(k, csv.rows.size()) << "no stress row at step " << cd.step;
    // Dump headers print the box with 6 digits: take the lengths from the CSV.
    const double lx = csv.at(k, "lx"), ly = csv.at(k, "ly");
    using fdem::minimum_image;
    // Dimer centroid = midpoint of its spheres (tags 2k+1, 2k+2 form grain k).
    std::map<long, std::pair<double, double>> pos;
    for (const auto& row : atoms[s].rows) pos[static_cast<long>(row[0])] = {row[1], row[2]};
    auto centroid = [&](long body) {
      const auto a = pos.at(2 * body - 1), b = pos.at(2 * body);
      return std::make_pair(a.first + 0.5 * minimum_image(b.first - a.first, lx),
                            a.second + 0.5 * minimum_image(b.second - a.second, ly));
    };
    double sxx = 0, syy = 0, sxy = 0, syx = 0;
    for (const auto& row : cd.rows) {
      // columns: x1 y1 z1 x2 y2 z2 id1 id2 periodic fx fy fz; the body of a sphere from
      // its tag (the stock column ms_id exists for fix multisphere only)
      const long b1 = (static_cast<long>(row[6]) + 1) / 2, b2 = (static_cast<long>(row[7]) + 1) / 2;
      if (b1 == b2) continue;
      const auto c1 = centroid(b1), c2 = centroid(b2);
      const double lxb = minimum_image(c2.first - c1.first, lx);
      const double lyb = minimum_image(c2.second - c1.second, ly);
      const double fx = -row[9], fy = -row[10];  // the dump holds the force on sphere 1
      sxx += fx * lxb;
      syy += fy * lyb;
      sxy += fx * lyb;
      syx += fy * lxb;
    }
    const double area = lx * ly;
    EXPECT_NEAR(sxx / area, csv.at(k, "sxx"), 1e-6 * kPressure);
    EXPECT_NEAR(syy / area, csv.at(k, "syy"), 1e-6 * kPressure);
    EXPECT_NEAR(0.5 * (sxy + syx) / area, csv.at(k, "sxy"), 1e-6 * kPressure);
    EXPECT_GT(syy / area, 0.5 * kPressure);
    ++compared;
  }
  EXPECT_GE(compared, 3);
}

// fdem/insert puts every sphere exactly where the packing says, on 1 and 2 ranks.
void check_insertion(int nprocs) {
  const std::string out = work_dir("insert_np" + std::to_string(nprocs));
  std::filesystem::remove_all(out);
  const std::string script = work_dir("insert") + "/in.insert";
  fdem::test::write_text(script, R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
write_dump all custom ${out}/atoms.dump id x y z vx vy vz modify format "%d %.17g %.17g %.17g %.17g %.17g %.17g"
)");
  const auto r = run_driver(script, {{"packing", packing_dir()}, {"out", out}}, nprocs,
                            out + ".log");
  expect_ok(r);
  const fdem::Packing pk = fdem::read_packing(packing_dir(), {false});
  const auto snaps = fdem::test::read_dump(out + "/atoms.dump");
  ASSERT_EQ(snaps.size(), 1u);
  std::vector<fdem::PackingCircle> circles;
  for (const auto& cs : pk.circles) circles.insert(circles.end(), cs.begin(), cs.end());
  ASSERT_EQ(snaps[0].rows.size(), circles.size());
  double worst = 0.0;
  for (const auto& row : snaps[0].rows) {
    const auto& c = circles.at(static_cast<std::size_t>(row[0]) - 1);
    const double dx = std::remainder(row[1] - c.x, pk.Lx), dy = std::remainder(row[2] - c.y, pk.Ly);
    worst = std::max({worst, std::fabs(dx), std::fabs(dy), std::fabs(row[3])});
    EXPECT_EQ(row[4], 0.0);
    EXPECT_EQ(row[5], 0.0);
    EXPECT_EQ(row[6], 0.0);
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_NE(r.output.find("fdem: critical time step"), std::string::npos);
}

// compute fdem/stress/virial (pair virial minus the per-body correction) is the same
// Love–Weber stress as compute fdem/stress (sum over the gathered contacts): equal in the
// state read from a restart, on 1 and 2 ranks. During the run they differ by the contact
// dashpot: the pair virial has the forces as applied (half-step velocities), the gather
// recomputes them with the end-of-step velocities.
TEST(PluginStress, VirialFormEqualsContactSum) {
  const std::string out = work_dir("stress_virial");
  std::filesystem::create_directories(out);
  const std::string script = out + "/in.virial";
  fdem::test::write_text(script, R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
newton off
atom_modify map array
read_restart ${resume}
include ${scripts}/in.fdem_contact_model
timestep ${dt}
compute full all fdem/stress
compute fast all fdem/stress/virial
thermo_style custom step c_full[1] c_fast[1] c_full[2] c_fast[2]
thermo_modify format float %.15g
thermo 50
run 200
)");
  for (int np : {1, 2}) {
    const auto r = run_driver(script,
                              {{"resume", main_dir() + "/consolidated.restart"},
                               {"dt", main_dt()}, {"out", out}},
                              np, out + "/log");
    expect_ok(r);
    const std::string num = "\\s+([-+0-9.eE]+)";
    const std::regex row("\\n\\s*(\\d+)" + num + num + num + num + "(?=\\s*\\n)");
    int rows = 0;
    for (auto it = std::sregex_iterator(r.output.begin(), r.output.end(), row);
         it != std::sregex_iterator(); ++it, ++rows) {
      const double sxx = std::stod((*it)[2]), fxx = std::stod((*it)[3]);
      const double syy = std::stod((*it)[4]), fyy = std::stod((*it)[5]);
      const double tol = rows == 0 ? 1e-10 : 1e-3;  // first row: the restart's state
      EXPECT_NEAR(fxx, sxx, tol * sxx) << "np " << np << " row " << rows;
      EXPECT_NEAR(fyy, syy, tol * syy) << "np " << np << " row " << rows;
      EXPECT_GT(sxx, 0.5 * kPressure);
    }
    EXPECT_EQ(rows, 5) << r.output;
  }
}

TEST(PluginInsert, ExactPositionsOnOneRank) { check_insertion(1); }
TEST(PluginInsert, ExactPositionsOnTwoRanks) { check_insertion(2); }

TEST(PluginInsert, MalformedFileNamesFileAndLine) {
  const std::string bad = work_dir("bad_packing");
  fdem::test::write_dimer_packing(bad, fdem::test::DimerLattice{});
  std::ifstream in(bad + "/grains.csv");
  std::string text, line;
  int n = 0;
  while (std::getline(in, line)) {
    if (++n == 3) line = "1,abc" + line.substr(line.find(',', 2));
    text += line + "\n";
  }
  in.close();
  fdem::test::write_text(bad + "/grains.csv", text);
  const std::string out = work_dir("bad_out");
  const auto r = run_driver(work_dir("insert") + "/in.insert", {{"packing", bad}, {"out", out}},
                            1, out + "/log");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("grains.csv:3"), std::string::npos) << r.output;
}

// fdem/insert runs the validation of `fourier_gen check` (core/packing_validation.h), so
// the DEM never starts from a packing that check rejects: two square grains that
// overlap are refused by both, with the same message naming contours.csv and its line;
// moved apart, the same folder is accepted by both.
TEST(PluginInsert, RefusesAPackingThatCheckRejects) {
  const std::string dir = work_dir("refused");
  const std::string script = dir + "/in.insert";
  fdem::test::write_text(script, R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
)");
  // Squares of side 8 mm, each with one circle inside, at a centre distance `d`.
  const auto write = [&](const std::string& pk, double d) {
    std::filesystem::remove_all(pk);
    std::vector<fdem::test::PlacedPolygon> grains;
    for (int k = 0; k < 2; ++k)
      grains.push_back({fdem::test::square_outline(4e-3), {{{0.0, 0.0}, 3.9e-3}}, 0.0125 + k * d, 0.025, 0.3 * k});
    fdem::test::write_polygon_packing(pk, 0.05, 0.05, grains);
  };
  const auto check = [&](const std::string& pk, std::string& output) {
    const std::string log = pk + ".check.log";
    const int rc = std::system((std::string(FDEM_FOURIER_GEN) + " check " + pk + " > " + log + " 2>&1").c_str());
    output = slurp(log);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  };
  std::string out;
  const std::string good = dir + "/apart", bad = dir + "/overlapping";
  write(good, 0.025);
  EXPECT_EQ(check(good, out), 0) << out;
  const auto ok = run_driver(script, {{"packing", good}, {"out", dir + "/apart_out"}}, 1, dir + "/apart.log");
  expect_ok(ok);

  write(bad, 6e-3);  // 2 mm of the squares overlap
  const std::string msg = bad + "/contours.csv:2: grains 0 and 1 overlap";
  EXPECT_EQ(check(bad, out), 1) << out;
  EXPECT_NE(out.find(msg), std::string::npos) << out;
  const auto r = run_driver(script, {{"packing", bad}, {"out", dir + "/overlapping_out"}}, 1,
                            dir + "/overlapping.log");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fdem/insert: " + bad + " is not a valid packing folder"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(msg), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("fdem/insert: 2 grains"), std::string::npos) << "inserted anyway: " << r.output;
}

// Box deformation without contacts: every body centre keeps its fractional coordinates.
TEST(PluginBiaxial, AffineRemapIsExact) {
  const std::string pk = work_dir("loose_packing");
  fdem::test::DimerLattice loose;
  loose.spacing = 16e-3;  // far apart: no contact during the deformation
  // Centroids on the lattice points, so the first row and column straddle the periodic
  // boundaries: their spheres sit a box length away from their body's frame.
  std::vector<fdem::test::PlacedDimer> grains;
  for (int j = 0; j < loose.ny; ++j)
    for (int i = 0; i < loose.nx; ++i)
      grains.push_back({i * loose.spacing, j * loose.spacing, 0.7 * (i + 3 * j)});
  fdem::test::write_dimer_packing(pk, loose, loose.nx * loose.spacing, loose.ny * loose.spacing,
                                  grains);
  const std::string out = work_dir("affine");
  std::filesystem::remove_all(out);
  const std::string script = out + ".in";
  fdem::test::write_text(script, R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
compute s all fdem/stress thickness 1
fix bx all fdem/biaxial stress s x erate 0.3 y erate -0.2 every 10
variable lx equal lx
variable ly equal ly
write_dump all custom ${out}/before.dump id x y modify format "%d %.17g %.17g"
print "BOX0 ${lx} ${ly}"
run 2000
write_dump all custom ${out}/after.dump id x y modify format "%d %.17g %.17g"
print "BOX1 ${lx} ${ly}"
)");
  for (int np : {1, 2}) {
    std::filesystem::remove_all(out);
    const auto r = run_driver(script, {{"packing", pk}, {"out", out}}, np, out + ".log");
    expect_ok(r);
    auto b = fdem::test::read_dump(out + "/before.dump")[0];
    auto a = fdem::test::read_dump(out + "/after.dump")[0];
    // Dump headers print the box with 6 digits: take the lengths from `print`.
    std::smatch m0, m1;
    ASSERT_TRUE(std::regex_search(r.output, m0, std::regex("BOX0 (\\S+) (\\S+)")));
    ASSERT_TRUE(std::regex_search(r.output, m1, std::regex("BOX1 (\\S+) (\\S+)")));
    const double lx0 = std::stod(m0[1]), ly0 = std::stod(m0[2]);
    const double lx1 = std::stod(m1[1]), ly1 = std::stod(m1[2]);
    b.hi[0] = b.lo[0] + lx0;
    b.hi[1] = b.lo[1] + ly0;
    a.hi[0] = a.lo[0] + lx1;
    a.hi[1] = a.lo[1] + ly1;
    EXPECT_GT(lx1, lx0);
    EXPECT_LT(ly1, ly0);
    auto centroids = [](const fdem::test::DumpSnapshot& s) {
      const double lx = s.hi[0] - s.lo[0], ly = s.hi[1] - s.lo[1];
      std::map<long, std::pair<double, double>> p, c;
      for (const auto& row : s.rows) p[static_cast<long>(row[0])] = {row[1], row[2]};
      for (long g = 1; 2 * g <= static_cast<long>(p.size()); ++g) {
        const auto u = p[2 * g - 1], v = p[2 * g];
        c[g] = {u.first + 0.5 * std::remainder(v.first - u.first, lx),
                u.second + 0.5 * std::remainder(v.second - u.second, ly)};
      }
      return c;
    };
    const auto c0 = centroids(b), c1 = centroids(a);
    double worst = 0.0;
    for (const auto& [g, p0] : c0) {
      const auto p1 = c1.at(g);
      worst = std::max({worst, std::fabs(std::remainder(p1.first - p0.first * lx1 / lx0, lx1)),
                        std::fabs(std::remainder(p1.second - p0.second * ly1 / ly0, ly1))});
    }
    EXPECT_LT(worst, 1e-12) << "on " << np << " ranks";
  }
}

// A body that moves to the other rank through the periodic x boundary while it sits at
// the y boundary (its spheres have ghosts of ghosts there) must keep its spheres where
// the body puts them. LIGGGHTS 3.8.0's fix multisphere, at the step after the move,
// overwrites a sphere with a stale periodic image from the old rank, so that its image
// flag is one box length off (and the sphere is lost for good if it then crosses the
// boundary, as in the study's d3_0.02 case), unless fix fdem/corner_ghost_reset runs after
// it (docs/fix_fdem_corner_ghost_reset.md). The run without the reset shows that this
// case reaches the bug; the run with it tests the cure. fix fdem/rigid2d needs no reset:
// it runs the same case without one. The unwrapped distance between the dimer's two
// spheres (xu = x + ix·Lx) must stay the dimer's length.
TEST(PluginMultisphere, BodyMigratingAtPeriodicCornerKeepsItsSpheres) {
  const std::string pk = work_dir("corner_packing");
  const double lx = 0.1, ly = 0.05;  // 2 ranks split x: sub-domains [0, lx/2), [lx/2, lx)
  const fdem::test::DimerLattice shape;
  fdem::test::write_dimer_packing(pk, shape, lx, ly, {{1e-4, ly - 1e-3, 0.0}});
  const std::string out = work_dir("corner");
  const std::string script = out + ".in";
  fdem::test::write_text(script, R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
if "${reset} == 0" then "unfix msghost"
fix pull all gravity 100 vector -1 0 0
neigh_modify every 1 delay 0 check no
dump d all custom 1 ${out}/xu.dump id x xu
dump_modify d sort id format "%d %.17g %.17g"
variable natoms equal atoms
run 300
print "AFTER ${natoms}"
)");
  // reset 2: fix fdem/rigid2d, which has no fix msghost to keep or remove.
  for (int reset : {1, 0, 2}) {
    std::filesystem::remove_all(out);
    const char* integrator = reset == 2 ? "rigid2d" : "multisphere";
    // LAMMPS's own trigger: the script's neigh_modify rebuilds every step, which is what
    // misplaces the sphere; fix fdem/neighbor_trigger would decide the rebuilds itself.
    const auto r = run_driver(script, {{"packing", pk}, {"out", out}, {"dt", "1e-5"},
                                       {"integrator", integrator}, {"neighbor_trigger", "lammps"},
                                       {"reset", std::to_string(reset)}}, 2, out + ".log");
    expect_ok(r);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex("AFTER (\\S+)"))) << r.output;
    EXPECT_EQ(std::stod(m[1]), 2.0);
    const auto snaps = fdem::test::read_dump(out + "/xu.dump");
    ASSERT_EQ(snaps.size(), 301u);
    double worst = 0.0, last_x1 = 0.0;
    for (const auto& s : snaps) {
      ASSERT_EQ(s.rows.size(), 2u);
      worst = std::max(worst, std::fabs(s.rows[1][2] - s.rows[0][2] - 2.0 * shape.half_gap));
      last_x1 = s.rows[0][1];
    }
    // The body did cross x = 0: its centroid (atom 1 + half_gap) started at 1e-4.
    EXPECT_GT(last_x1 + shape.half_gap, lx / 2) << "reset " << reset;
    EXPECT_LT(last_x1 + shape.half_gap, lx) << "reset " << reset;
    if (reset)
      EXPECT_LT(worst, 1e-9) << integrator;
    else
      EXPECT_GT(worst, lx / 2) << "fix multisphere no longer misplaces this sphere: is the "
                                  "reset still needed?";
  }
}

// The sample's thickness and density come from the packing: fdem/insert records them,
// the styles default to them, keep them through a restart file, and refuse a value that
// contradicts them (docs/fix_fdem_packing.md). A packing with t = 0.5 m and ρ = 2000
// kg/m³, so that no old default (1 m, 2650) can pass for it.
TEST(PluginPacking, ThicknessAndDensityComeFromThePacking) {
  const std::string dir = work_dir("sample_values");
  std::filesystem::remove_all(dir);
  fdem::test::write_disc_packing(dir + "/pk", 0.05, 0.05,
                                 {{0.0125, 0.025, 4e-3}, {0.0375, 0.025, 4e-3}}, 0.5, 2000.0);
  const std::string inserted = dir + "/in.inserted", resumed = dir + "/in.resumed";
  fdem::test::write_text(inserted, R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
compute s all fdem/stress erate 1
compute sv all fdem/stress/virial thickness 0.5
compute bad all fdem/stress ${bad_keyword} ${bad_value}
fix rot all fdem/rotation 1
fix d all fdem/dump 1 ${out}/dumps_inserted rotation rot
run 0
write_restart ${out}/sample.restart
)");
  fdem::test::write_text(resumed, R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
newton off
atom_modify map array
read_restart ${out}/sample.restart
include ${scripts}/in.fdem_contact_model
timestep 1e-6
compute s all fdem/stress erate 1
fix rot all fdem/rotation 1
fix d all fdem/dump 1 ${out}/dumps_resumed rotation rot
run 0
compute bad all fdem/stress/virial thickness ${bad_value}
)");
  const auto header_thickness = [&](const std::string& dumps) {
    std::ifstream in(dumps + "/grains.0.csv");
    std::string line;
    std::getline(in, line);
    std::smatch m;
    return std::regex_search(line, m, std::regex("thickness=(\\S+)")) ? std::stod(m[1]) : -1.0;
  };
  const std::vector<std::pair<std::string, std::string>> vars = {{"packing", dir + "/pk"},
                                                                 {"out", dir}};
  auto with = [&](std::vector<std::pair<std::string, std::string>> more) {
    more.insert(more.begin(), vars.begin(), vars.end());
    return more;
  };
  // A value that contradicts the packing is refused, naming both values.
  auto r = run_driver(inserted, with({{"bad_keyword", "density"}, {"bad_value", "2650"}}), 1,
                      dir + "/bad_density.log");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("density 2650 contradicts the packing's density 2000"),
            std::string::npos) << r.output;
  // Agreeing values are accepted; the dump headers carry the packing's thickness.
  r = run_driver(inserted, with({{"bad_keyword", "thickness"}, {"bad_value", "0.5"}}), 1,
                 dir + "/inserted.log");
  expect_ok(r);
  EXPECT_EQ(header_thickness(dir + "/dumps_inserted"), 0.5);
  // After read_restart, without fdem/insert: the same values, and the same refusal.
  r = run_driver(resumed, with({{"bad_value", "1"}}), 1, dir + "/resumed.log");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("thickness 1 contradicts the packing's thickness 0.5"),
            std::string::npos) << r.output;
  EXPECT_EQ(header_thickness(dir + "/dumps_resumed"), 0.5);
}

// fix fdem/packing packing DIR after read_restart: the record read from a packing folder
// (for restart files older than the record), which must agree with the file's record.
TEST(PluginPacking, RecordFromThePackingFolder) {
  const std::string dir = work_dir("sample_record");
  std::filesystem::remove_all(dir);
  const std::vector<fdem::test::PlacedDisc> discs = {{0.0125, 0.025, 4e-3}, {0.0375, 0.025, 4e-3}};
  fdem::test::write_disc_packing(dir + "/pk", 0.05, 0.05, discs, 0.5, 2000.0);
  fdem::test::write_disc_packing(dir + "/other", 0.05, 0.05, discs, 1.0, 2000.0);
  fdem::test::write_text(dir + "/in.write", R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
run 0
write_restart ${out}/sample.restart
)");
  fdem::test::write_text(dir + "/in.read", R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
newton off
atom_modify map array
read_restart ${out}/sample.restart
include ${scripts}/in.fdem_contact_model
fix fdem_packing all fdem/packing packing ${record}
timestep 1e-6
compute s all fdem/stress erate 1
fix rot all fdem/rotation 1
fix d all fdem/dump 1 ${out}/dumps_${tag} rotation rot
run 0
)");
  expect_ok(run_driver(dir + "/in.write", {{"packing", dir + "/pk"}, {"out", dir}}, 1, dir + "/write.log"));
  const auto read = [&](const std::string& record, const std::string& tag) {
    return run_driver(dir + "/in.read", {{"out", dir}, {"record", record}, {"tag", tag}}, 1, dir + "/" + tag + ".log");
  };
  expect_ok(read(dir + "/pk", "same"));
  expect_ok(read("none", "none"));
  auto r = read(dir + "/other", "other");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("the restart file gives thickness 0.5 and density 2000, but the sample already has "
                          "thickness 1 and density 2000 (" + dir + "/other/packing.json)"),
            std::string::npos) << r.output;
  r = read(dir + "/missing", "missing");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(dir + "/missing/packing.json: cannot open file"), std::string::npos) << r.output;
}

// A setting out of its range stops the job before the packing is even inserted, naming
// the setting, its value and the allowed range (fdem/check_settings).
// The main job (in.biaxial) on the test packing with one setting changed, on 1 rank.
fdem::test::RunResult run_main_job_with(const std::string& out, const std::string& name,
                                        const std::string& value) {
  std::filesystem::remove_all(out);
  // LAMMPS keeps the first -var of a name: the changed setting goes first.
  std::vector<std::pair<std::string, std::string>> vars = {{name, value}, {"packing", packing_dir()}};
  for (auto& v : base_vars(out)) vars.push_back(v);
  return run_driver(kScripts + "/in.biaxial", vars, 1, out + ".log");
}

TEST(PluginSettings, BadSettingRefusedBeforeTheFirstStep) {
  const auto r = run_main_job_with(work_dir("bad_setting"), "strain_rate", "-1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("setting strain_rate = '-1'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("allowed: in (0, 100]"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("fdem/insert"), std::string::npos) << "ran past the check";
}

// The gain of the last fix fdem/biaxial with ID `fix_id` that LIGGGHTS echoed to `log`.
std::string servo_gain_in_log(const std::string& log, const std::string& fix_id) {
  std::ifstream in(log);
  const std::regex fix_line("^fix " + fix_id + R"( all fdem/biaxial .* gain ([0-9.e+-]+) )");
  std::string line, gain;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, fix_line)) gain = m[1];
  return gain;
}

// The shear servo's loop gain per update grows with G · dt: by default (servo_gain_shear 0)
// in.fdem_shear gives fix fdem/biaxial G = 48/dt_safety; a positive gain is used as given.
TEST(PluginSettings, ShearServoGainFollowsTheTimeStepFactor) {
  const auto gain_in_log = [](const std::string& log) { return servo_gain_in_log(log, "shear"); };
  for (const auto& [vars, gain] :
       std::vector<std::pair<std::vector<std::pair<std::string, std::string>>, std::string>>{
           {{}, "160"},  // the default dt_safety, 0.3
           {{{"dt_safety", "0.4"}}, "120"},
           {{{"dt_safety", "0.4"}, {"servo_gain_shear", "300"}}, "300"}}) {
    const std::string out = work_dir("servo_gain_follows_dt");
    const auto r = resume(main_dir() + "/consolidated.restart", out, 1, vars);
    expect_ok(r);
    EXPECT_EQ(gain_in_log(out + ".log"), gain) << (vars.empty() ? "defaults" : vars[0].second);
  }
}

// bench/in.bench_plugin (bench_plugin.sh, profile_step.sh) runs both stages with and
// without the project's styles from a consolidated sample, its shear servo with the
// study's gain: the benchmarks measure the scripts the study runs.
TEST(PluginBench, BenchInputRunsEveryStageWithTheStudysServoGain) {
  for (const std::string stage : {"consolidation", "shear"})
    for (const std::string styles : {"0", "1"}) {
      const std::string out = work_dir("bench_" + stage + styles);
      std::filesystem::remove_all(out);
      std::filesystem::create_directories(out);
      const auto r = run_driver("bench/in.bench_plugin",
                                {{"resume", main_dir() + "/consolidated.restart"}, {"out", out},
                                 {"dt", main_dt()}, {"stage", stage}, {"styles", styles},
                                 {"steps", "20"}},
                                1, out + ".log");
      expect_ok(r);
      EXPECT_NE(slurp(out + ".log").find("Loop time"), std::string::npos) << stage << " styles " << styles;
      if (stage == "shear" && styles == "1") {
        EXPECT_EQ(servo_gain_in_log(out + ".log", "bx"), "160");  // 48/dt_safety at the default 0.3
      }
    }
}

// The project's force loop of pair_style gran (docs/pair_gran_fdem.md) does the packaged
// loop's arithmetic in its order: consolidation and shear give the same bytes with
// either loop, on 1 and on 2 ranks (where ghost pairs are computed on both ranks).
TEST(PluginContactLoop, LeanLoopGivesThePackagedLoopsBitsOnOneAndTwoRanks) {
  for (const int np : {1, 2}) {
    std::map<std::string, std::string> dirs;
    for (const std::string loop : {"packaged", "lean"}) {
      const std::string out = work_dir("loop_" + loop + std::to_string(np));
      std::filesystem::remove_all(out);
      auto vars = base_vars(out);
      vars.push_back({"packing", packing_dir()});
      vars.push_back({"contact_loop", loop});
      const auto r = run_driver(kScripts + "/in.biaxial", vars, np, out + ".log");
      expect_ok(r);
      EXPECT_NE(slurp(out + ".log").find("fdem: pair gran force loop " + loop), std::string::npos)
          << loop << " on " << np << " ranks";
      dirs[loop] = out;
    }
    for (const char* csv : {"/consolidation.csv", "/shear.csv"}) {
      const std::string a = slurp(dirs["packaged"] + csv), b = slurp(dirs["lean"] + csv);
      ASSERT_FALSE(a.empty()) << csv;
      EXPECT_TRUE(a == b) << csv << " differs between the loops on " << np << " ranks";
    }
  }
}

// With more than one atom type the lean loop reads each pair's coefficients by the two
// spheres' types (with one, it takes them once): half the spheres of a clump sample as
// type 2, every property different for the 1-2 and 2-2 pairs, squeezed on 1 and 2 ranks,
// give the same positions and velocities to the bit with either loop, and other ones
// than with every property that of 1-1 pairs.
TEST(PluginContactLoop, LeanLoopGivesThePackagedLoopsBitsWithTwoAtomTypes) {
  const std::string packing = fdem::test::generated_packing("two_types", 120, "0.12");
  const char* script = R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
shell mkdir ${out}
atom_style granular
atom_modify map array
boundary p p f
newton off
units si
processors * * 1
region cell block 0 1 0 1 -0.02 0.02 units box
create_box 2 cell
communicate single vel yes
neighbor ${skin} bin
neigh_modify delay 0
fix mat_kn all property/global kn peratomtypepair 2 4e8 ${kn12} ${kn12} 6e8
fix mat_kt all property/global kt peratomtypepair 2 3e8 2e8 2e8 4e8
fix mat_gn all property/global gamman peratomtypepair 2 1e4 2e4 2e4 3e4
fix mat_gt all property/global gammat peratomtypepair 2 1e4 1.5e4 1.5e4 2e4
fix mat_mu all property/global coefficientFriction peratomtypepair 2 0.5 0.3 0.3 0.7
fix fdem_packing all fdem/packing
pair_style gran model hooke/stiffness tangential history
include ${scripts}/in.fdem_contact_loop_${contact_loop}
pair_coeff * *
fdem/integrator rigid2d packing ${packing}
include ${scripts}/in.fdem_integrator_${fdem_integrator}
fdem/insert ${packing} type 1
group half id 1:700
set group half type 2
timestep 2e-6
dump s all custom 100 ${out}/spheres.dump id type x y vx vy
dump_modify s sort id format "%d %d %.17g %.17g %.17g %.17g"
compute sv all fdem/stress/virial
fix squeeze all fdem/biaxial stress sv x erate -10 y erate -15 every 100000
thermo_style custom step
run 1500
)";
  for (const int np : {1, 2}) {
    std::map<std::string, std::string> dumps;
    for (const std::string run : {"packaged", "lean", "lean_1-1"}) {
      const std::string loop = run == "packaged" ? "packaged" : "lean";
      const std::string out = work_dir("loop_two_types_" + run + std::to_string(np));
      std::filesystem::remove_all(out);
      fdem::test::write_text(out + ".in", script);
      const auto r = run_driver(out + ".in", {{"packing", packing}, {"out", out}, {"contact_loop", loop},
                                              {"kn12", run == "lean_1-1" ? "4e8" : "5e8"}},
                                np, out + ".log");
      expect_ok(r);
      EXPECT_NE(slurp(out + ".log").find("fdem: pair gran force loop " + loop), std::string::npos) << run;
      dumps[run] = slurp(out + "/spheres.dump");
      ASSERT_EQ(fdem::test::read_dump(out + "/spheres.dump").size(), 16u) << run;
    }
    EXPECT_TRUE(dumps["packaged"] == dumps["lean"]) << "the loops differ on " << np << " ranks";
    EXPECT_FALSE(dumps["lean"] == dumps["lean_1-1"]) << "the 1-2 stiffness changed nothing";
  }
}

// Any other model, or an option of this one, runs LIGGGHTS's packaged loop; the loop
// keyword takes only its two values.
TEST(PluginContactLoop, OtherModelsRunThePackagedLoop) {
  const std::string out = work_dir("loop_other_model");
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  const std::string script = out + "/in.other";
  fdem::test::write_text(script,
      "include ${scripts}/in.fdem_defaults\natom_modify map array\nread_restart ${resume}\n"
      "newton off\ninclude ${scripts}/in.fdem_contact_model\ntimestep ${dt}\n"
      "pair_style gran model hooke/stiffness tangential history tangential_damping off\n"
      "pair_coeff * *\nrun 10\n");
  const auto r = run_driver(script, {{"scripts", kScripts}, {"resume", main_dir() + "/consolidated.restart"},
                                     {"dt", main_dt()}, {"out", out}}, 1, out + "/log");
  expect_ok(r);
  const std::string log = slurp(out + "/log");
  const auto lean = log.find("fdem: pair gran force loop lean");
  const auto packaged = log.find("fdem: pair gran force loop packaged");
  EXPECT_NE(packaged, std::string::npos) << log;
  EXPECT_TRUE(lean == std::string::npos || lean < packaged) << "the last run must be packaged";

  fdem::test::write_text(script, "include ${scripts}/in.fdem_defaults\natom_modify map array\n"
                                 "read_restart ${resume}\nnewton off\n"
                                 "include ${scripts}/in.fdem_contact_model\n"
                                 "pair_modify fdem_loop fast\n");
  const auto bad = run_driver(script, {{"scripts", kScripts}, {"resume", main_dir() + "/consolidated.restart"},
                                       {"out", out}}, 1, out + "/bad.log");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("fdem_loop needs 'packaged' or 'lean'"), std::string::npos) << bad.output;
}

// Runs that leave the regime the results assume stop with a message naming the cause,
// the step and the setting to change, instead of writing a result.
TEST(PluginFailures, TimeStepAboveTheCriticalStepStops) {
  const std::string out = work_dir("dt_too_large");
  const auto r = run_main_job_with(out, "dt", "1e-3");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("time step 0.001 s exceeds the critical step"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the integration is unstable"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/consolidated.restart"));
  EXPECT_FALSE(std::filesystem::exists(out + "/shear.csv"));
}

// An error LIGGGHTS finds on one rank ends the run through MPI_Abort; its message (which
// error->one prints to the screen only, not to the log file) must reach the screen
// rather than die in its buffer.
TEST(PluginFailures, ErrorOnOneRankIsPrintedBeforeTheAbort) {
  const std::string dir = work_dir("error_one");
  const std::string script = dir + "/in.error_one";
  fdem::test::write_text(script, fdem::test::kScriptFailingOnOneRank);
  for (int np : {1, 2}) {
    const auto r = run_driver(script, {}, np, dir + "/log");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("ERROR on proc 0: fix fdem/csv: cannot open "
                            "'/nonexistent_fdem_dir/x.csv.part' for writing"),
              std::string::npos)
        << np << " ranks:\n" << r.output;
  }
}

TEST(PluginFailures, OscillatingServoStops) {
  // A gain thousands of times the tuned one, with a rate limit that lets it act: the box
  // overshoots the target at every evaluation.
  const std::string out = work_dir("servo_oscillation");
  const auto r = resume(main_dir() + "/consolidated.restart", out, 1,
                        {{"servo_gain_shear", "1e6"}, {"servo_max_rate_shear", "2000"}});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("the servo of sigma_xx oscillates"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("lower the gain"), std::string::npos) << r.output;
}

TEST(PluginFailures, ShearFasterThanQuasiStaticStops) {
  // The main run's inertial number is ~1e-4 (PluginMain checks it is below 1e-3): a limit
  // far below it must stop the shear at its first check.
  const std::string out = work_dir("not_quasistatic");
  const auto r = resume(main_dir() + "/consolidated.restart", out, 1, {{"max_inertial", "1e-9"}});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("the shear is not quasi-static"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("max_inertial = 1e-09"), std::string::npos) << r.output;
}

}  // namespace
