// A clump is a rigid body (docs/verification.md, "Clump rigid body"): a dimer (two
// overlapping circles, one multisphere body) alone in the cell, under a pure torque τ,
// must turn as θ(t) − θ0 = ½ (τ/I) t², ω = (τ/I) t, with I the moment of inertia about
// z of the packing (grains.csv `inertia`, the true outline's, which fdem/insert passes
// to fix multisphere), its centre at rest; once the torque is removed (a second run
// without it) its angular velocity, hence angular momentum I ω, stays constant and θ
// grows linearly.
//
// Pure torque: fix addforce with atom-style forces F ẑ × (x − c)/h on the two spheres
// (c the body's centre, h the distance of a sphere's centre from it): each sphere gets
// a force of magnitude F perpendicular to its arm, whatever the angle, so the net force
// is zero and τ = 2 h F exactly.
#include "run_helpers.h"
#include "test_packing.h"
#include "verification_util.h"

#include "core/packing_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace {

using fdem::test::run_driver;
using fdem::test::work_dir;
using fdem::verify::column;

constexpr double kBox = 0.1, kXc = 0.05, kYc = 0.05, kTheta0 = 0.3;
constexpr double kDt = 1e-6;
constexpr int kSpinSteps = 10000, kFreeSteps = 10000, kEvery = 1000;
constexpr double kAlpha = 2e4;  // target τ/I (rad/s²): ω reaches 200 rad/s, θ 1 rad

const char* kScript = R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
variable fx atom -${F}*(y-${yc})/${h}
variable fy atom ${F}*(x-${xc})/${h}
fix torque all addforce v_fx v_fy 0
dump d all custom ${every} ${out}/spheres.dump id x y omegaz
dump_modify d sort id format "%d %.17g %.17g %.17g"
run ${nspin}
unfix torque
run ${nfree}
)";

TEST(ClumpRigidBody, PureTorqueThenFreeRotation) {
  const fdem::test::DimerLattice shape;  // circles of 3.25 mm, centres ±2 mm from the centroid
  const std::string pk = work_dir("clump_packing");
  fdem::test::write_dimer_packing(pk, shape, kBox, kBox, {{kXc, kYc, kTheta0}});
  const fdem::Packing p = fdem::read_packing(pk, {false});
  const double I = p.grains[0].inertia, h = shape.half_gap;
  const double F = kAlpha * I / (2 * h);
  const double alpha = 2 * h * F / I;

  const std::string out = work_dir("clump");
  std::filesystem::remove_all(out);
  fdem::test::write_text(out + ".in", kScript);
  auto num = [](double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  auto vars = fdem::verify::run_vars(pk, out, {4e8, 0.75, 0.0, 0.0, kDt});
  vars.insert(vars.end(), {{"F", num(F)}, {"h", num(h)}, {"xc", num(kXc)}, {"yc", num(kYc)},
                           {"every", std::to_string(kEvery)}, {"nspin", std::to_string(kSpinSteps)},
                           {"nfree", std::to_string(kFreeSteps)}});
  const auto r = run_driver(out + ".in", vars, 1, out + ".log");
  ASSERT_NO_FATAL_FAILURE(fdem::verify::expect_ok(r));

  struct Sample {
    long step;
    double theta, omega, xc, yc;
  };
  std::vector<Sample> s;
  double unwrapped = kTheta0;
  for (const auto& snap : fdem::test::read_dump(out + "/spheres.dump")) {
    if (!s.empty() && snap.step == s.back().step) continue;  // end of run 1 = start of run 2
    const auto a = fdem::verify::by_id(snap);
    const int ix = column(snap, "x"), iy = column(snap, "y"), iw = column(snap, "omegaz");
    ASSERT_EQ(a.size(), 2u);
    const double dx = a.at(2)[ix] - a.at(1)[ix], dy = a.at(2)[iy] - a.at(1)[iy];
    EXPECT_NEAR(std::hypot(dx, dy), 2 * h, 1e-12) << "the clump must stay rigid";
    unwrapped += std::remainder(std::atan2(dy, dx) - unwrapped, 2 * M_PI);
    EXPECT_EQ(a.at(1)[iw], a.at(2)[iw]) << "both spheres carry the body's ω";
    s.push_back({snap.step, unwrapped, a.at(1)[iw], 0.5 * (a.at(1)[ix] + a.at(2)[ix]),
                 0.5 * (a.at(1)[iy] + a.at(2)[iy])});
  }
  ASSERT_EQ(s.size(), static_cast<std::size_t>((kSpinSteps + kFreeSteps) / kEvery + 1));

  // Torque phase. Tolerance 1.5/n relative after n steps: velocity Verlet turns the body
  // by exactly ½ α dt² n(n − 1) (relative −1/n) and gives ω = α dt (n − ½) (−1/(2n)),
  // because fix multisphere sums the spheres' forces at a run's setup before fix addforce
  // adds its own, so the first half kick of the run has no torque (LIGGGHTS fix order).
  // A wrong inertia (e.g. the two circles' sum, which counts their lens twice: +2.6 %)
  // or torque fails by far.
  const std::size_t n_spin = kSpinSteps / kEvery;
  for (std::size_t k = 1; k <= n_spin; ++k) {
    const double t = s[k].step * kDt, n = static_cast<double>(s[k].step);
    const double theta_exact = 0.5 * alpha * t * t, omega_exact = alpha * t;
    EXPECT_NEAR(s[k].theta - kTheta0, theta_exact, 1.5 / n * theta_exact) << "t " << t;
    EXPECT_NEAR(s[k].omega, omega_exact, 1.0 / n * omega_exact) << "t " << t;
  }
  const Sample& spun = s[n_spin];
  const double t_spin = spun.step * kDt;
  std::printf("[clump] torque %.6g N m, I %.6g kg m^2: after %g s theta - theta0 = %.9f rad "
              "(analytic %.9f), omega = %.9f rad/s (analytic %.9f)\n", 2 * h * F, I, t_spin,
              spun.theta - kTheta0, 0.5 * alpha * t_spin * t_spin, spun.omega, alpha * t_spin);

  // Free phase: no torque, so the angular momentum and ω are exactly constant (1e-12), θ
  // advances by ω t (1e-6 rad after 2 rad: the quaternion update errs by O((ω dt)³) per
  // step, ω dt = 2e-4).
  double worst_omega = 0, worst_theta = 0;
  for (std::size_t k = n_spin + 1; k < s.size(); ++k) {
    worst_omega = std::max(worst_omega, std::fabs(s[k].omega / spun.omega - 1));
    worst_theta = std::max(worst_theta, std::fabs(s[k].theta - spun.theta -
                                                  spun.omega * (s[k].step - spun.step) * kDt));
  }
  EXPECT_LT(worst_omega, 1e-12);
  EXPECT_LT(worst_theta, 1e-6);
  // The centre never moved (zero net force).
  for (const auto& x : s) {
    EXPECT_NEAR(x.xc, kXc, 1e-12);
    EXPECT_NEAR(x.yc, kYc, 1e-12);
  }
  std::printf("[clump] free rotation over %g s: max |omega/omega0 - 1| = %.1e, max theta "
              "deviation from linear %.1e rad (theta advanced %.6f rad)\n", kFreeSteps * kDt,
              worst_omega, worst_theta, s.back().theta - spun.theta);
}

}  // namespace
