// The disc path (docs/fix_fdem_nve_disc.md): a D3 = 0 packing run as plain spheres (fix
// fdem/nve/disc) against the same packing run as one-sphere multisphere bodies, through
// the project's own input scripts, on 1 and 2 ranks, and resumed from a restart file.
// The two integrators advance the same equations (same mass, polar inertia, contact law,
// box control); DEM is chaotic, so after the first contact events they are two
// realisations of one loading and are compared statistically.
#include "integrator_runs.h"
#include "run_helpers.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace {

using namespace fdem::test;

constexpr int kGrains = 150;

const IntegratorRun& disc_run(const std::string& integrator, int nprocs) {
  return integrator_run("discs", kGrains, "0", integrator, nprocs);
}

TEST(DiscPath, DiscsAndMultisphereGiveTheSameSample) {
  const IntegratorRun& s = disc_run("discs", 1);
  const IntegratorRun& m = disc_run("multisphere", 1);
  ASSERT_FALSE(HasFailure());
  // The same CSV files and the same sample at the start, whichever the integrator.
  expect_same_start(s, m);
  ASSERT_FALSE(HasFailure());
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
  std::printf("[disc] discs vs multisphere: phi/phi0 %.6f vs %.6f, q/p max |diff| %.4f, mean "
              "%.4f, final q/p %.4f vs %.4f\n", phi_s, phi_m, d.max, d.mean,
              s.shear.rows.back()[s.shear.column("q_over_p")],
              m.shear.rows.back()[m.shear.column("q_over_p")]);
  EXPECT_LT(d.max, 0.02);
  EXPECT_LT(d.mean, 0.01);
  EXPECT_GT(s.shear.rows.back()[s.shear.column("q_over_p")], 0.2);  // it did shear
}

// Plain spheres stay in the plane exactly: created at z = 0 at rest, every contact
// normal is in the plane, and fix fdem/nve/disc never writes z, v_z, ω_x, ω_y.
TEST(DiscPath, DiscsStayInThePlane) {
  const IntegratorRun& s = disc_run("discs", 1);
  ASSERT_FALSE(HasFailure());
  expect_planar(s, kGrains);
}

// 1 and 2 ranks: round-off of the domain decomposition, then chaos. Same tolerances as
// the comparison of the integrators, for the same reason.
TEST(DiscPath, DiscsOnOneAndTwoRanksAgree) {
  const IntegratorRun& a = disc_run("discs", 1);
  const IntegratorRun& b = disc_run("discs", 2);
  ASSERT_FALSE(HasFailure());
  expect_same_start(a, b);
  const double phi_a = consolidated_solid_fraction(a), phi_b = consolidated_solid_fraction(b);
  EXPECT_NEAR(phi_a / phi_b, 1.0, 1e-4);
  const CurveDifference d = compare_shear(a.shear, b.shear);
  std::printf("[disc] discs 1 vs 2 ranks: phi/phi0 %.6f vs %.6f, q/p max |diff| %.4f, mean "
              "%.4f\n", phi_a, phi_b, d.max, d.mean);
  EXPECT_LT(d.max, 0.02);
  EXPECT_LT(d.mean, 0.01);
}

// Resuming the sphere path from a shear restart file is the same run (as for clumps,
// PluginRestart.ResumedShearContinuesTheCurve): fix fdem/restart stores the spheres' forces
// and torques, the restart file their inertia and orientation (fix property/atom), fix
// fdem/biaxial the servo, the box rates and the streaming velocities, and the interrupted
// run re-neighbours at the file's step as the resumed one does. Every column of every row
// equal to the CSV's digits over the whole resumed shear (was 1e-10 after 4400 steps).
TEST(DiscPath, ResumedDiscShearContinuesTheCurve) {
  constexpr long kExactSteps = 1000000;
  const IntegratorRun& full = disc_run("discs", 1);
  ASSERT_FALSE(HasFailure());
  const double worst = resumed_difference(full, kExactSteps, "discs");
  std::printf("[disc] resumed vs uninterrupted disc shear: worst relative difference %.3g\n", worst);
  EXPECT_EQ(worst, 0.0);
}

// An explicit `discs` on a packing of clumps names the grain, before anything runs; so
// does `spheres`, the old spelling of discs that scripts and case lists may still give.
TEST(DiscPath, DiscsRefuseAPackingOfClumps) {
  const std::string pk = generated_packing("few_clumps", 20, "0.12");
  for (const std::string integrator : {"discs", "spheres"}) {
    const std::string out = work_dir("disc_refused_" + integrator);
    const auto r = run_driver("input_scripts/in.biaxial",
                              {{"packing", pk}, {"out", out}, {"integrator", integrator}}, 1,
                              out + "/log");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("integrator " + integrator + " needs one circle per grain, but grain"),
              std::string::npos) << r.output;
  }
}

}  // namespace
