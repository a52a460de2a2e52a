// The disc path (docs/fix_fdem_nve_disc.md): a D3 = 0 packing run as plain spheres (fix
// fdem/nve/disc) against the same packing run as one-sphere multisphere bodies, through
// the project's own input scripts, on 1 and 2 ranks, and resumed from a restart file.
// The two integrators advance the same equations (same mass, polar inertia, contact law,
// box control); DEM is chaotic, so after the first contact events they are two
// realisations of one loading and are compared statistically.
#include "run_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

namespace {

using fdem::CsvTable;
using fdem::test::read_output_csv;
using fdem::test::run_driver;
using fdem::test::work_dir;

constexpr int kGrains = 150;
constexpr int kOutputEvery = 200;
const std::string kShearStrain = "0.01";

// A packing folder written by `fourier_gen pack` (anew, into a folder it creates).
std::string generated_packing(const std::string& name, int n, const std::string& d3) {
  const std::string dir = work_dir("disc_packings") + "/" + name;
  std::filesystem::remove_all(dir);
  const std::string cmd = std::string(FDEM_FOURIER_GEN) + " pack --n " + std::to_string(n) +
                          " --d3 " + d3 + " --seed 4 --radius-min 0.004 --radius-max 0.008 --out " +
                          dir + " > " + dir + ".log 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return dir;
}

std::string disc_packing() { return generated_packing("discs", kGrains, "0"); }

// in.biaxial with a dump of the out-of-plane degrees of freedom during the shear.
const char* kScript = R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
fdem/check_settings
include ${scripts}/in.fdem_setup
include ${scripts}/in.fdem_consolidate
dump planar all custom ${output_every} ${out}/planar.dump id z vz omegax omegay
dump_modify planar format "%d %.17g %.17g %.17g %.17g"
include ${scripts}/in.fdem_shear
)";

struct DiscRun {
  std::string out;
  CsvTable consolidation, shear;
};

// The run `name` with this integrator on `nprocs` ranks (run once per test binary run).
const DiscRun& disc_run(const std::string& integrator, int nprocs) {
  static std::map<std::string, DiscRun> runs;
  const std::string name = integrator + "_np" + std::to_string(nprocs);
  if (runs.count(name)) return runs[name];
  DiscRun& r = runs[name];
  r.out = work_dir("disc_" + name);
  std::filesystem::remove_all(r.out);
  const std::string script = r.out + ".in";
  fdem::test::write_file(script, kScript);
  const auto res = run_driver(script,
                              {{"packing", disc_packing()}, {"out", r.out},
                               {"integrator", integrator}, {"target_strain", kShearStrain},
                               {"output_every", std::to_string(kOutputEvery)},
                               {"thermo_every", "5000"}, {"restart_every", "1000"}},
                              nprocs, r.out + ".log");
  EXPECT_EQ(res.exit_code, 0) << res.output.substr(res.output.size() > 4000 ? res.output.size() - 4000 : 0);
  EXPECT_EQ(res.output.find("ERROR"), std::string::npos) << res.output;
  EXPECT_NE(res.output.find("fdem/integrator: " + integrator), std::string::npos);
  r.consolidation = read_output_csv(r.out + "/consolidation.csv");
  r.shear = read_output_csv(r.out + "/shear.csv");
  return r;
}

// Solid fraction relative to the packing's: the grains' area is fixed, so
// φ/φ0 = 1/(1 − ε_v), at the end of the consolidation.
double consolidated_solid_fraction(const DiscRun& r) {
  return 1.0 / (1.0 - r.consolidation.rows.back()[r.consolidation.column("eps_v")]);
}

// The largest and the mean |Δ(q/p)| between two shear curves, row by row: both shears
// start from a consolidated state on a multiple of the output interval and run at the
// same rate and time step, so row k is at the same axial strain in both.
struct CurveDifference {
  double max = 0.0, mean = 0.0;
};
CurveDifference compare_shear(const CsvTable& a, const CsvTable& b) {
  EXPECT_EQ(a.rows.size(), b.rows.size());
  CurveDifference d;
  const std::size_t n = std::min(a.rows.size(), b.rows.size());
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_NEAR(a.at(k, "eps_a"), b.at(k, "eps_a"), 1e-9) << "row " << k;
    const double dq = std::fabs(a.at(k, "q_over_p") - b.at(k, "q_over_p"));
    d.max = std::max(d.max, dq);
    d.mean += dq / n;
  }
  return d;
}

TEST(DiscPath, SpheresAndMultisphereGiveTheSameSample) {
  const DiscRun& s = disc_run("spheres", 1);
  const DiscRun& m = disc_run("multisphere", 1);
  ASSERT_FALSE(HasFailure());
  // The same CSV files whichever the integrator.
  EXPECT_EQ(s.consolidation.header, m.consolidation.header);
  EXPECT_EQ(s.shear.header, m.shear.header);
  ASSERT_GT(s.shear.rows.size(), 10u);
  // The same sample at the start: contacts of the inserted packing (step 0).
  EXPECT_EQ(s.consolidation.at(0, "step"), 0.0);
  EXPECT_EQ(s.consolidation.at(0, "n_contacts"), m.consolidation.at(0, "n_contacts"));
  // Consolidated solid fraction and q/p: the integrators differ in round-off (fix
  // multisphere turns a quaternion and places the sphere at xcm + R·0), which the
  // sign-switching damping and the contact events amplify, so after a few thousand steps
  // the runs are two realisations of one loading. On this sample (polydisperse discs,
  // r0 4–8 mm) they stay close: measured |Δφ|/φ < 1e-6, q/p within 0.0011 (mean 0.0004)
  // to 1 % strain. (A sample of nearly equal discs, r0 6–7 mm, jams into states 3 % apart
  // in φ, for 1 against 2 ranks of one integrator as much as between integrators: single
  // realisations of it cannot be compared.) Tolerances: 1e-4 in φ; q/p max 0.02 (the
  // 1-rank/2-rank tolerance of the clump tests), mean 0.01.
  const double phi_s = consolidated_solid_fraction(s), phi_m = consolidated_solid_fraction(m);
  EXPECT_NEAR(phi_s / phi_m, 1.0, 1e-4);
  const CurveDifference d = compare_shear(s.shear, m.shear);
  std::printf("[disc] spheres vs multisphere: phi/phi0 %.6f vs %.6f, q/p max |diff| %.4f, mean "
              "%.4f, final q/p %.4f vs %.4f\n", phi_s, phi_m, d.max, d.mean,
              s.shear.rows.back()[s.shear.column("q_over_p")],
              m.shear.rows.back()[m.shear.column("q_over_p")]);
  EXPECT_LT(d.max, 0.02);
  EXPECT_LT(d.mean, 0.01);
  EXPECT_GT(s.shear.rows.back()[s.shear.column("q_over_p")], 0.2);  // it did shear
}

// Plain spheres stay in the plane exactly: created at z = 0 at rest, every contact
// normal is in the plane, and fix fdem/nve/disc never writes z, v_z, ω_x, ω_y.
TEST(DiscPath, SpheresStayInThePlane) {
  const DiscRun& s = disc_run("spheres", 1);
  ASSERT_FALSE(HasFailure());
  const auto snaps = fdem::test::read_dump(s.out + "/planar.dump");
  ASSERT_GT(snaps.size(), 5u);
  for (const auto& snap : snaps) {
    ASSERT_EQ(snap.rows.size(), static_cast<std::size_t>(kGrains));
    for (const auto& row : snap.rows)
      for (int c = 1; c <= 4; ++c)
        ASSERT_EQ(row[c], 0.0) << snap.columns[c] << " of atom " << row[0] << " at step "
                               << snap.step;
  }
}

// 1 and 2 ranks: round-off of the domain decomposition, then chaos. Same tolerances as
// the comparison of the integrators, for the same reason.
TEST(DiscPath, SpheresOnOneAndTwoRanksAgree) {
  const DiscRun& a = disc_run("spheres", 1);
  const DiscRun& b = disc_run("spheres", 2);
  ASSERT_FALSE(HasFailure());
  EXPECT_EQ(a.consolidation.at(0, "n_contacts"), b.consolidation.at(0, "n_contacts"));
  const double phi_a = consolidated_solid_fraction(a), phi_b = consolidated_solid_fraction(b);
  EXPECT_NEAR(phi_a / phi_b, 1.0, 1e-4);
  const CurveDifference d = compare_shear(a.shear, b.shear);
  std::printf("[disc] spheres 1 vs 2 ranks: phi/phi0 %.6f vs %.6f, q/p max |diff| %.4f, mean "
              "%.4f\n", phi_a, phi_b, d.max, d.mean);
  EXPECT_LT(d.max, 0.02);
  EXPECT_LT(d.mean, 0.01);
}

// Resuming the sphere path from a shear restart file continues the curve: fix
// fdem/restart stores the spheres' forces and torques, the restart file their inertia and
// orientation (fix property/atom), fix fdem/biaxial the box rates. As for clumps
// (PluginRestart.ResumedShearContinuesTheCurve), only the summation order of the forces
// may differ (neighbour lists rebuilt at the restart), a 1e-16 difference that chaos
// amplifies: measured identical to the CSV's 10 digits for 4000 steps, 1e-10 after 4400,
// 6e-6 after 8400. Required 1e-8 over the 2500 steps after the restart, as for clumps.
TEST(DiscPath, ResumedSphereShearContinuesTheCurve) {
  constexpr long kExactSteps = 2500;
  const DiscRun& full = disc_run("spheres", 1);
  ASSERT_FALSE(HasFailure());
  const CsvTable& f = full.shear;
  long restart_step = -1;
  for (std::size_t k = 1; k + 3 < f.rows.size() && restart_step < 0; ++k) {
    const long st = static_cast<long>(f.at(k, "step"));
    if (std::filesystem::exists(full.out + "/shear." + std::to_string(st) + ".restart"))
      restart_step = st;
  }
  ASSERT_GT(restart_step, 0) << "no shear restart file in " << full.out;
  const std::string out = work_dir("disc_resumed");
  std::filesystem::remove_all(out);
  const auto r = run_driver("input_scripts/in.biaxial_resume",
                            {{"resume", full.out + "/shear." + std::to_string(restart_step) + ".restart"},
                             {"out", out}, {"target_strain", kShearStrain},
                             {"output_every", std::to_string(kOutputEvery)},
                             {"thermo_every", "5000"}, {"restart_every", "1000"}},
                            1, out + ".log");
  ASSERT_EQ(r.exit_code, 0) << r.output.substr(r.output.size() > 4000 ? r.output.size() - 4000 : 0);
  EXPECT_NE(r.output.find("fdem/integrator: spheres"), std::string::npos);
  const CsvTable part = read_output_csv(out + "/shear.csv");
  ASSERT_GT(part.rows.size(), 2u);
  std::map<long, std::size_t> row_of_step;
  for (std::size_t k = 0; k < f.rows.size(); ++k) row_of_step[static_cast<long>(f.at(k, "step"))] = k;
  double worst = 0.0;
  for (std::size_t k = 0; k < part.rows.size(); ++k) {
    const long st = static_cast<long>(part.at(k, "step"));
    ASSERT_TRUE(row_of_step.count(st)) << "step " << st << " not in the full run";
    if (st > restart_step + kExactSteps) break;
    for (const char* col : {"eps_a", "sxx", "syy", "q_over_p", "n_contacts", "a_c"}) {
      const double ref = f.at(row_of_step[st], col), v = part.at(k, col);
      worst = std::max(worst, std::fabs(v - ref) / std::max(std::fabs(ref), 1e-3));
    }
  }
  EXPECT_EQ(part.rows.back()[part.column("step")], f.rows.back()[f.column("step")]);
  std::printf("[disc] resumed vs uninterrupted sphere shear: worst relative difference %.3g over "
              "%ld steps\n", worst, kExactSteps);
  EXPECT_LT(worst, 1e-8);
}

// An explicit `spheres` on a packing of clumps names the grain, before anything runs.
TEST(DiscPath, SpheresRefuseAPackingOfClumps) {
  const std::string pk = generated_packing("clumps", 20, "0.12");
  const std::string out = work_dir("disc_refused");
  const auto r = run_driver("input_scripts/in.biaxial",
                            {{"packing", pk}, {"out", out}, {"integrator", "spheres"}}, 1,
                            out + "/log");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("integrator spheres needs one circle per grain, but grain"),
            std::string::npos) << r.output;
}

}  // namespace
