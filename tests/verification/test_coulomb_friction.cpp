// Coulomb friction of one loaded contact (docs/verification.md, "Coulomb friction").
//
// Two equal discs in a periodic row along x: the cell is Lx = 2 D with D = 2R − δ, so
// each disc touches the other on both sides (once directly, once through the periodic
// boundary), each contact with overlap δ and normal force F_n = k_n δ, and nothing
// moves. A force +T along y on disc 1 and −T on disc 2 (fix addforce on groups by atom
// id) loads both contacts tangentially with T/2 each; the discs do not rotate (the two
// contacts' torques cancel). With the tangential spring k_t and Coulomb limit μ F_n per
// contact:
//   - T < 2 μ F_n: the contacts stick. At rest, the tangential force of each contact is
//     T/2 and the relative tangential displacement of the discs u = y1 − y2 is the
//     spring's T/(2 k_t); it stays there (no creep).
//   - T > 2 μ F_n: the contacts slide. The tangential force is μ F_n exactly, and the
//     discs accelerate apart along y: ü = 2 (T − 2 μ F_n) / m.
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

using fdem::test::DumpSnapshot;
using fdem::test::run_driver;
using fdem::test::work_dir;
using fdem::verify::column;

constexpr double kR = 5e-3;
constexpr double kOverlap = 2e-6;  // δ; F_n = k_n δ = 800 N
constexpr double kKn = 4e8, kKtOverKn = 0.75, kKt = kKn * kKtOverKn;
constexpr double kMu = 0.5;
constexpr double kFn = kKn * kOverlap;
constexpr double kLimit = 2 * kMu * kFn;  // largest T the two contacts hold
constexpr double kDt = 2e-8;

std::string write_row() {
  const std::string pk = work_dir("friction_packing");
  const double lx = 2 * (2 * kR - kOverlap);
  fdem::test::write_disc_packing(pk, lx, 0.03, {{0.25 * lx, 0.015, kR}, {0.75 * lx, 0.015, kR}});
  return pk;
}

const char* kScript = R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
group g1 id 1
group g2 id 2
variable T equal ${Tmax}*${ramp}
variable mT equal -v_T
fix k1 g1 addforce 0 v_T 0
fix k2 g2 addforce 0 v_mT 0
compute pgl all pair/gran/local id force_normal force_tangential
dump c all local ${every} ${out}/contacts.dump c_pgl[4] c_pgl[5] c_pgl[7] c_pgl[8]
dump_modify c format "%.17g %.17g %.17g %.17g"
dump d all custom ${every} ${out}/discs.dump id y vy
dump_modify d sort id format "%d %.17g %.17g"
run ${nload}
variable T equal ${Tmax}
run ${nhold}
)";

// One output step: the two contacts' |F_n|, |F_t| and the discs' relative motion.
struct Sample {
  double t = 0, u = 0, du = 0;
  double fn[2] = {0, 0}, ft[2] = {0, 0};
};

std::vector<Sample> run_case(const std::string& name, double tmax, bool ramp, double gamma_n,
                             int nload, int nhold, int every) {
  const std::string pk = write_row();
  const std::string out = work_dir(name);
  std::filesystem::remove_all(out);
  fdem::test::write_text(out + ".in", kScript);
  auto vars = fdem::verify::run_vars(pk, out, {kKn, kKtOverKn, gamma_n, kMu, kDt});
  vars.insert(vars.end(), {{"Tmax", std::to_string(tmax)}, {"ramp", ramp ? "ramp(0,1)" : "1"},
                           {"nload", std::to_string(nload)}, {"nhold", std::to_string(nhold)},
                           {"every", std::to_string(every)}});
  const auto r = run_driver(out + ".in", vars, 1, out + ".log");
  std::vector<Sample> samples;
  fdem::verify::expect_ok(r);
  if (testing::Test::HasFatalFailure()) return samples;
  const auto discs = fdem::test::read_dump(out + "/discs.dump");
  const auto contacts = fdem::test::read_dump(out + "/contacts.dump");
  EXPECT_EQ(discs.size(), contacts.size());
  for (std::size_t k = 0; k < std::min(discs.size(), contacts.size()); ++k) {
    if (k > 0 && discs[k].step == discs[k - 1].step) continue;  // end of run 1 = start of run 2
    const auto d = fdem::verify::by_id(discs[k]);
    const int iy = column(discs[k], "y"), iv = column(discs[k], "vy");
    Sample s;
    s.t = discs[k].step * kDt;
    s.u = d.at(1)[iy] - d.at(2)[iy];
    s.du = d.at(1)[iv] - d.at(2)[iv];
    const DumpSnapshot& c = contacts[k];
    EXPECT_EQ(c.rows.size(), 2u) << "step " << c.step << ": the two contacts of the row";
    if (c.rows.size() != 2u) return {};
    for (int j = 0; j < 2; ++j) {
      const auto& row = c.rows[j];
      s.fn[j] = std::hypot(row[0], row[1]);
      s.ft[j] = std::hypot(row[2], row[3]);
    }
    samples.push_back(s);
  }
  return samples;
}

// Stick: T ramps to 0.9 of the limit in 2e-4 s, then holds for 2e-4 s. gamma_n = 4e4
// (tangential dashpot m* γ_n as well) damps the relative mode, ω = √(4 k_t/m) = 7.6e4
// rad/s, at β = γ_n/ω = 0.53: after the hold the ramp's lag (7 %) has decayed by
// exp(−γ_n · 2e-4 s) = 3e-4.
// Tolerance 1e-3 on F_t = T/2 and u = T/(2 k_t): the contact normals tilt by φ = u/D as
// the discs shift, so the normal forces push along y with F_n φ per contact, which the
// tangential forces also carry: F_t = T/2 + F_n φ, relative F_n/(2 R k_t) = 2.7e-4.
TEST(CoulombFriction, SticksBelowTheLimit) {
  const double T = 0.9 * kLimit;
  const auto s = run_case("friction_stick", T, true, 4e4, 10000, 10000, 1000);
  if (HasFatalFailure()) return;
  ASSERT_EQ(s.size(), 21u);
  const double u_exact = T / (2 * kKt);
  double u_max = 0.0;
  for (std::size_t k = 10; k < s.size(); ++k) u_max = std::max(u_max, s[k].u);
  const Sample& end = s.back();
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(end.ft[j], T / 2, 1e-3 * T / 2) << "contact " << j;
    EXPECT_NEAR(end.fn[j], kFn, 1e-3 * kFn) << "contact " << j;
    EXPECT_LT(end.ft[j], kMu * end.fn[j]) << "contact " << j;
  }
  EXPECT_NEAR(end.u, u_exact, 1e-3 * u_exact);
  // Bounded: during the hold the displacement never exceeds the static one by more than
  // the damped overshoot of the ramp's end, does not creep over the last 2e-5 s (1e-4 of
  // u), and the discs are at rest: the ramp's rate u/2e-4 s = 6e-3 m/s, decayed by
  // exp(−γ_n · 2e-4 s), leaves 2e-6 m/s; asserted < 1e-5 m/s.
  EXPECT_LT(u_max, 1.02 * u_exact);
  EXPECT_NEAR(s[s.size() - 2].u, end.u, 1e-4 * u_exact) << "creep during the hold";
  EXPECT_LT(std::fabs(end.du), 1e-5) << "still moving";
  std::printf("[friction] stick T = %g N: F_t = %.6f, %.6f N (T/2 = %g), u = %.6e m "
              "(T/2kt = %.6e), mu F_n = %.4f N, relative velocity %.1e m/s\n", T, end.ft[0],
              end.ft[1], T / 2, end.u, u_exact, kMu * end.fn[0], end.du);
}

// Slide: T = 1.5 times the limit from the start, no damping (with damping, compute
// pair/gran/local, which re-evaluates the contacts without updating their history,
// would report the spring plus dashpot force whenever its F_n comes out slightly larger
// than the step's: with γ_n = 0, F_n depends on the positions only and is the step's).
// The spring loads to μ F_n, then slips. Every sliding sample: F_t = μ F_n to 1e-12
// (the history model rescales the spring to the limit). The relative velocity grows
// linearly, ü = 2 (T − 2 μ F_n)/m within 2 % (averaged from slip onset to the end): as
// the discs slide, u grows to 1.8e-5 m, the overlap drops by u²/(2D) (at the end F_n
// −0.8 %, net force +1.7 %) and the normals tilt by u/D (their y push adds 2 F_n u/D,
// +0.7 % of the net force); both grow as u², so their average over the window is ~1/4
// of the final +2.4 %.
TEST(CoulombFriction, SlidesAboveTheLimit) {
  const double T = 1.5 * kLimit;
  const auto s = run_case("friction_slide", T, false, 0.0, 2000, 2000, 100);
  if (HasFatalFailure()) return;
  ASSERT_EQ(s.size(), 41u);
  const fdem::Packing p = fdem::read_packing(work_dir("friction_packing"), {false});
  const double m = p.grains[0].mass;
  int first = -1, sliding = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const bool slip = s[k].ft[0] >= kMu * s[k].fn[0] * (1 - 1e-9) &&
                      s[k].ft[1] >= kMu * s[k].fn[1] * (1 - 1e-9);
    if (!slip) {
      EXPECT_LT(first, 0) << "contact stuck again at t = " << s[k].t;
      continue;
    }
    if (first < 0) first = static_cast<int>(k);
    ++sliding;
    for (int j = 0; j < 2; ++j)
      EXPECT_NEAR(s[k].ft[j], kMu * s[k].fn[j], 1e-12 * kFn) << "t " << s[k].t << " contact " << j;
    if (k > 0) EXPECT_GT(s[k].du, s[k - 1].du) << "sliding must accelerate";
  }
  ASSERT_GE(sliding, 20) << "the contacts should slide for most of the run";
  // Grows well beyond the largest displacement the springs can hold, μ F_n / k_t.
  EXPECT_GT(s.back().u, 5 * kMu * kFn / kKt);
  const double accel = (s.back().du - s[first].du) / (s.back().t - s[first].t);
  const double accel_exact = 2 * (T - kLimit) / m;
  EXPECT_NEAR(accel, accel_exact, 0.02 * accel_exact);
  std::printf("[friction] slide T = %g N: F_t/(mu F_n) - 1 = %.1e, u = %.3e m (mu Fn/kt = "
              "%.3e), relative acceleration %.1f m/s^2 (analytic %.1f)\n", T,
              s.back().ft[0] / (kMu * s.back().fn[0]) - 1, s.back().u, kMu * kFn / kKt, accel,
              accel_exact);
}

}  // namespace
