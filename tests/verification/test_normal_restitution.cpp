// Head-on collision of two discs (docs/verification.md, "Normal restitution"): the
// linear spring-dashpot of hooke/stiffness with its damping given per unit effective
// mass must give the restitution coefficient and the contact duration of the damped
// oscillator of the pair.
//
// LIGGGHTS (normal_model_hooke_stiffness.h, absolute_damping off): F_n = k_n δ − m* γ_n
// v_n with m* = m1 m2 / (m1 + m2), the masses being the bodies' (fdem/insert gives every
// sphere its body's mass, pair_gran_base.h takes the spheres' rmass). The overlap obeys
// δ'' + γ_n δ' + (k_n/m*) δ = 0: ω0 = √(k_n/m*), β = γ_n/(2 ω0), ω_d = ω0 √(1 − β²).
// The force may become tensile near the end (limitForce off), so the contact ends at
// δ = 0 after exactly half a damped period:
//     t_c = π / ω_d,     e = exp(−γ_n t_c / 2) = exp(−π β / √(1 − β²)).
//
// Initial velocities: the `velocity` command does not reach multisphere bodies (fix
// multisphere overwrites the spheres' velocities with its bodies'), so the two bodies
// are given equal and opposite impulses with fix addforce before the collision; the
// velocities are then measured, not assumed.
#include "run_helpers.h"
#include "test_packing.h"
#include "verification_util.h"

#include "core/packing_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace {

using fdem::test::run_driver;
using fdem::test::work_dir;
using fdem::verify::column;

constexpr double kR1 = 5e-3, kR2 = 4e-3;  // unequal discs: m* is not m/2
constexpr double kGap = 1e-5;             // initial surface gap (m)
constexpr double kLx = 0.05, kLy = 0.03;  // no contact through the periodic images
constexpr double kKn = 4e8;
constexpr double kDt = 2e-8;              // ~2500 steps per contact
constexpr int kKickSteps = 500;           // impulse during 1e-5 s
constexpr int kRunSteps = 8000;           // approach, contact (~5e-5 s), separation
constexpr double kApproach = 0.2;         // target relative velocity (m/s)

struct Collision {
  double e = 0.0, duration = 0.0;  // measured
  double e_exact = 0.0, duration_exact = 0.0;
};

Collision collide(double gamma_n) {
  const std::string name = "restitution_g" + std::to_string(static_cast<long>(gamma_n));
  const std::string pk = work_dir(name + "_packing");
  const double x1 = 0.02, x2 = x1 + kR1 + kR2 + kGap;
  fdem::test::write_disc_packing(pk, kLx, kLy, {{x1, 0.5 * kLy, kR1}, {x2, 0.5 * kLy, kR2}});
  const fdem::Packing p = fdem::read_packing(pk, {false});
  const double m1 = p.grains[0].mass, m2 = p.grains[1].mass, meff = m1 * m2 / (m1 + m2);
  // Impulse J = F (n − ½) dt on each body (fix multisphere sums the spheres' forces
  // before fix addforce adds its force at a run's setup, so the first half kick misses
  // it); the exact value does not matter, the velocities are measured.
  const double force = kApproach * meff / (kKickSteps * kDt);

  const std::string out = work_dir(name);
  std::filesystem::remove_all(out);
  const std::string script = out + ".in";
  fdem::test::write_text(script, R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
group g1 id 1
group g2 id 2
fix k1 g1 addforce ${F} 0 0
fix k2 g2 addforce -${F} 0 0
run ${nkick}
unfix k1
unfix k2
dump d all custom ${nkick} ${out}/x.dump id x vx
dump_modify d sort id format "%d %.17g %.17g"
run ${nrun}
)");
  auto vars = fdem::verify::run_vars(pk, out, {kKn, 0.75, gamma_n, 0.0, kDt});
  vars.push_back({"F", std::to_string(force)});
  vars.push_back({"nkick", std::to_string(kKickSteps)});
  vars.push_back({"nrun", std::to_string(kRunSteps)});
  const auto r = run_driver(script, vars, 1, out + ".log");
  Collision c;
  fdem::verify::expect_ok(r);
  if (testing::Test::HasFatalFailure()) return c;

  const auto snaps = fdem::test::read_dump(out + "/x.dump");
  EXPECT_EQ(snaps.size(), static_cast<std::size_t>(kRunSteps / kKickSteps + 1));
  if (snaps.size() < 2u) return c;
  const auto a = fdem::verify::by_id(snaps.front()), b = fdem::verify::by_id(snaps.back());
  const int ix = column(snaps[0], "x"), iv = column(snaps[0], "vx");
  const double touch = kR1 + kR2;
  const double gap0 = a.at(2)[ix] - a.at(1)[ix] - touch, gap1 = b.at(2)[ix] - b.at(1)[ix] - touch;
  const double v0 = a.at(2)[iv] - a.at(1)[iv], v1 = b.at(2)[iv] - b.at(1)[iv];
  // Free flight before and after: apart, approaching, then separating.
  EXPECT_GT(gap0, 0.0);
  EXPECT_GT(gap1, 0.0);
  EXPECT_LT(v0, 0.0);
  EXPECT_GT(v1, 0.0);
  EXPECT_NEAR(-v0, kApproach, 0.01 * kApproach);
  c.e = -v1 / v0;
  // Touch and release times from the straight flights before and after (the velocities
  // are constant there, velocity Verlet moves the centres exactly linearly).
  const double t0 = snaps.front().step * kDt, t1 = snaps.back().step * kDt;
  c.duration = (t1 - gap1 / v1) - (t0 + gap0 / -v0);

  const double w0 = std::sqrt(kKn / meff), beta = gamma_n / (2 * w0);
  const double wd = w0 * std::sqrt(1 - beta * beta);
  c.duration_exact = M_PI / wd;
  c.e_exact = std::exp(-gamma_n * c.duration_exact / 2);
  return c;
}

// Tolerances. e: the contact is switched on and off at step ends, so at entry and at
// exit the dashpot acts for up to one step too long or too short with the full relative
// velocity: |Δv| ≤ γ_n dt |v| at each end, |Δe| ≤ γ_n dt (1 + e) (the spring's share,
// k_n δ dt with δ < |v| dt, is (ω0 dt)² smaller). Measured well inside (see the doc).
// Duration: the force uses the half-step velocities and starts/ends at a step end: the
// error is below one time step (measured 0.13 dt and 0.5 dt).
void check(double gamma_n) {
  const Collision c = collide(gamma_n);
  if (testing::Test::HasFatalFailure()) return;
  const double tol_e = std::max(gamma_n * kDt * (1 + c.e_exact), 1e-5);
  EXPECT_NEAR(c.e, c.e_exact, tol_e) << "gamma_n " << gamma_n;
  EXPECT_NEAR(c.duration, c.duration_exact, kDt) << "gamma_n " << gamma_n;
  std::printf("[restitution] gamma_n %g: e = %.6f (analytic %.6f), t_c = %.6e s (analytic "
              "%.6e s)\n", gamma_n, c.e, c.e_exact, c.duration, c.duration_exact);
}

TEST(NormalRestitution, UndampedContactIsElastic) { check(0.0); }
TEST(NormalRestitution, LightDamping) { check(1e4); }
TEST(NormalRestitution, HeavyDamping) { check(4e4); }

}  // namespace
