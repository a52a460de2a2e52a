// The planar rigid-body engine (docs/fix_fdem_rigid2d.md): a D3 = 0.12 packing of clumps
// run with fix fdem/rigid2d against the same packing run with fix multisphere, through
// the project's own input scripts, on 1 and 2 ranks, and resumed from a restart file.
// Both integrate the same equations (mass, polar inertia, contact law, box control);
// their round-off differs (quaternions and 3D inertia in fix multisphere), so after the
// first contact events they are two realisations of one loading (integrator_runs.h).
#include "integrator_runs.h"
#include "run_helpers.h"

#include "core/packing_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

namespace {

using namespace fdem::test;

constexpr int kGrains = 120;
const char* kPacking = "clumps";

const IntegratorRun& clump_run(const std::string& integrator, int nprocs) {
  return integrator_run(kPacking, kGrains, "0.12", integrator, nprocs);
}

std::size_t n_spheres() {
  std::size_t n = 0;
  for (const auto& cs : fdem::read_packing(work_dir("integrator_packings") + "/" + kPacking,
                                           {false}).circles)
    n += cs.size();
  return n;
}

// Two integrators of the same equations differ, after the first contact events, as much
// as two realisations of one loading do; a 120-grain sample of irregular clumps is small
// enough for those to differ by a few hundredths in q/p. The yardstick is measured on the
// same sample: the difference between 1 and 2 ranks of each integrator (round-off of the
// domain decomposition, then chaos). The integrators must differ by no more than twice
// the larger of the two, and by less than 0.05 in q/p anywhere; the inserted sample (step
// 0) is the same to round-off, and the consolidated solid fraction within 1e-3.
TEST(Rigid2d, DiffersFromMultisphereAsRealisationsDo) {
  const IntegratorRun& r1 = clump_run("rigid2d", 1);
  const IntegratorRun& m1 = clump_run("multisphere", 1);
  const IntegratorRun& r2 = clump_run("rigid2d", 2);
  const IntegratorRun& m2 = clump_run("multisphere", 2);
  ASSERT_FALSE(HasFailure());
  expect_same_start(r1, m1);
  ASSERT_FALSE(HasFailure());
  const double phi_r = consolidated_solid_fraction(r1), phi_m = consolidated_solid_fraction(m1);
  EXPECT_NEAR(phi_r / phi_m, 1.0, 1e-3);
  const CurveDifference between = compare_shear(r1.shear, m1.shear);
  const CurveDifference ranks_r = compare_shear(r1.shear, r2.shear);
  const CurveDifference ranks_m = compare_shear(m1.shear, m2.shear);
  std::printf("[rigid2d] q/p |diff| max / mean: rigid2d vs multisphere %.4f / %.4f; 1 vs 2 "
              "ranks: rigid2d %.4f / %.4f, multisphere %.4f / %.4f; phi/phi0 %.6f vs %.6f; "
              "final q/p %.4f vs %.4f\n", between.max, between.mean, ranks_r.max, ranks_r.mean,
              ranks_m.max, ranks_m.mean, phi_r, phi_m,
              r1.shear.rows.back()[r1.shear.column("q_over_p")],
              m1.shear.rows.back()[m1.shear.column("q_over_p")]);
  EXPECT_LT(between.mean, 2.0 * std::max(ranks_r.mean, ranks_m.mean));
  EXPECT_LT(between.max, 0.05);
  EXPECT_LT(ranks_r.max, 0.05);
  EXPECT_GT(r1.shear.rows.back()[r1.shear.column("q_over_p")], 0.2);  // it did shear
}

// fix fdem/rigid2d never writes z, v_z, ω_x, ω_y of a sphere: they stay 0.0 exactly.
TEST(Rigid2d, SpheresStayInThePlane) {
  const IntegratorRun& r = clump_run("rigid2d", 1);
  ASSERT_FALSE(HasFailure());
  expect_planar(r, n_spheres());
}

// The bodies are global restart data, each sphere's body and offset per-atom restart
// data: a resumed shear is the same run, every column of every row equal to the CSV's
// digits over the whole resumed shear (as for the other integrators).
TEST(Rigid2d, ResumedShearContinuesTheCurve) {
  constexpr long kExactSteps = 1000000;
  const IntegratorRun& full = clump_run("rigid2d", 1);
  ASSERT_FALSE(HasFailure());
  const double worst = resumed_difference(full, kExactSteps, "rigid2d");
  std::printf("[rigid2d] resumed vs uninterrupted: worst relative difference %.3g\n", worst);
  EXPECT_EQ(worst, 0.0);
}

// The body table lies in strips of the sample (fix_modify order strips, the default) so
// that the per-sphere passes read it in the order they meet the bodies; by id it is read
// at random. The records move, the arithmetic does not: with the table in either order,
// a sample squeezed and damped, its table ordered afresh at the run's start and again at
// the first of many list builds after step 1000, has every sphere at the same position
// and velocity to the bit, on 1 and 2 ranks. Reading a centre by id from the strip-ordered
// table (as before the order existed) fails it.
TEST(Rigid2d, TheBodyTablesOrderKeepsEveryBit) {
  const std::string packing = generated_packing("rigid2d_order", kGrains, "0.12");
  for (const int np : {1, 2}) {
    std::string positions[2];
    for (const int strips : {0, 1}) {
      const std::string order = strips ? "strips" : "ids";
      const std::string out = work_dir("rigid2d_order_" + order + std::to_string(np));
      std::filesystem::remove_all(out);
      write_text(out + ".in", R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
fix_modify integrate order ${order}
dump s all custom 100 ${out}/spheres.dump id x y vx vy
dump_modify s sort id format "%d %.17g %.17g %.17g %.17g"
compute sv all fdem/stress/virial
fix damp all fdem/damping alpha 0.1
fix squeeze all fdem/biaxial stress sv x erate -10 y erate -15 every 100000
thermo_style custom step
run 1500
)");
      const auto r = run_driver(out + ".in", {{"packing", packing}, {"out", out},
                                              {"integrator", "rigid2d"}, {"order", order},
                                              {"skin", "1e-4"}},
                                np, out + ".log");
      ASSERT_EQ(r.exit_code, 0) << r.output.substr(r.output.size() > 3000 ? r.output.size() - 3000 : 0);
      positions[strips] = slurp(out + "/spheres.dump");
    }
    ASSERT_EQ(read_dump(work_dir("rigid2d_order_ids" + std::to_string(np)) + "/spheres.dump").size(), 16u);
    EXPECT_TRUE(positions[0] == positions[1]) << "positions differ on " << np << " ranks";
  }
}

}  // namespace
