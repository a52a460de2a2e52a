// Contact kinematics of clumps (docs/verification.md, "Clump kinematics in the deforming
// cell"): the relative motion a contact between two rigid clumps sees is that of the two
// BODIES, each moving rigidly about its centre of mass, not that of the two spheres in
// contact.
//
//  1. Affine: two heavy dimers carried by a prescribed deformation of the periodic box
//     (fix fdem/biaxial, both axes at a given strain rate). Each body centre moves with
//     the homogeneous field, each sphere rigidly with its body, so the contact's relative
//     displacement is the affine displacement of the body centres, Δ = (s − 1) ⊙ (c_q − c_p),
//     not of the sphere centres (docs/fix_fdem_biaxial.md, "Contact kinematics in the
//     deforming cell"): the spring holds −kt ξ, ξ = Δ − (Δ·n) n, the normal force kn δ with
//     δ from the deformed geometry (centres stretched, offsets rigid).
//  2. The same pair across the periodic corner (each dimer straddling a boundary, its
//     contact sphere in another image than its centre), on 1 and 2 ranks: the same forces.
//  3. Rigid rotation of a pair: two dimers crossed about one common centre, spun with the
//     same angular acceleration: no relative motion anywhere, the spring stays 0.
//  4. Rolling without slip: two dimers side by side turned in opposite senses (gears):
//     equal contact-point velocities, the spring stays 0; turned in the same sense, it
//     grows as kt times the relative displacement of the contact points, d_c (θ_p + θ_q).
//  5. Coulomb sliding with a turning normal: a dumbbell spun about a hub (a circle of
//     another clump at the dumbbell's centre): the contact slides at the limit while its
//     normal turns by ~1 rad; F_t = μ F_n, perpendicular to the current normal, along
//     the sliding direction; the normal force stays kn δ.
//
// The bodies are made so heavy (density 1e12 kg/m³) that the contact forces move them by
// about 1e-12 m during a test (1, 2) or change their prescribed motion by < 1e-4
// (3–5, where fix addforce turns them with a pure torque, F ẑ × (x − c)/h on each sphere
// at distance h from the body centre c, as test_clump_rigid_body.cpp does). No damping
// (γ_n = γ_t = 0): the contact dump (fix fdem/dump), which re-evaluates the contacts at
// the end of the step without updating their history, then reports the step's spring.
#include "run_helpers.h"
#include "test_packing.h"
#include "verification_util.h"

#include "core/micro_dump.h"
#include "core/packing_reader.h"
#include "core/periodic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

namespace {

using Eigen::Vector2d;
using fdem::test::run_driver;
using fdem::test::work_dir;

constexpr double kBox = 0.1;
constexpr double kKn = 4e8, kKtOverKn = 0.75, kKt = kKtOverKn * kKn;
constexpr double kDt = 1e-6;
constexpr double kDensity = 1e12;
constexpr double kOverlap = 5e-6;  // δ0: F_n ≈ 2000 N

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

Vector2d rotated(Vector2d v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

Vector2d perp(Vector2d n) { return {-n.y(), n.x()}; }  // ẑ × n

// The dimer of the tests (fdem::test::DimerLattice: circles of 3.25 mm, centres ±2 mm
// from the centroid on the body axis), heavy.
fdem::test::DimerLattice heavy_dimer() {
  fdem::test::DimerLattice d;
  d.density = kDensity;
  return d;
}

// Body ids of the dumps: grain id + 1 (docs/formats.md); p is grain 0, q grain 1.
constexpr std::int64_t kP = 1, kQ = 2;

// The force a contact of the dump exerts on body `on` (the dump gives the force on q).
Vector2d force_on(const fdem::Contact& c, std::int64_t on) {
  return c.body_q == on ? c.force : Vector2d(-c.force);
}
// Its normal pointing towards body `on`.
Vector2d normal_towards(const fdem::Contact& c, std::int64_t on) {
  return c.body_q == on ? c.normal : Vector2d(-c.normal);
}

// ---------------------------------------------------------------------------------------
// 1, 2. Affine motion of two dimers.
//
// Both dimers stand upright (θ = π/2: sphere tags 1, 3 below, 2, 4 above their centres).
// The lower sphere of p touches the upper sphere of q; the sphere branch l_s (lower sphere
// of p → upper sphere of q) is at β = 10° to x, |l_s| = 2R − δ0. The sphere offsets from
// the centres are d_p = (0, −a), d_q = (0, +a), so the body branch is
//     l_b = c_q − c_p = l_s − D,  D = d_q − d_p = (0, 2a) = (0, 4 mm):
// l_s = (6.396, 1.128) mm at 10°, l_b = (6.396, −2.872) mm at −24.2°. The other three
// sphere pairs are ≥ 7.0 mm apart (> 2R = 6.5 mm): one contact.
//
// The box: x stretches, y shortens at 1 /s for 200 steps of 1 µs (s = 1 ± 2e-4). The
// centres keep their fractional coordinates, the bodies do not turn, so after m moves the
// sphere branch is s_m ⊙ l_b + D, and the tangential spring holds the relative motion
// of the bodies, Δ = (s_{N−1} − 1) ⊙ l_b (the dump of step N sees N moves of the
// positions and the spring of step N's force, N − 1 moves; test_affine_kinematics.cpp).
// With ε = s − 1 = (e, −e) and the normal at β, the tangential part of an affine
// displacement of a branch l at angle α is (Δ·t) = −e |l| sin(α + β):
//   body centres:   −e |l_b| sin(−14.2°) = +0.245 e |l_b| → F_t = −kt Δ·t ≈ −103 N on q;
//   sphere centres: −e |l_s| sin(20°)    = −0.342 e |l_s| → F_t ≈ +133 N:
// opposite signs, so a code that streamed the spheres with the field at their own centres
// fails by far. The normal force kn δ, δ = 2R − |s ⊙ l_b + D| ≈ 3.6 µm (≈ 1450 N; with
// sphere centres 2R − |s ⊙ l_s|, 4 % more).
constexpr double kBeta = 10.0 * M_PI / 180.0;
constexpr double kRate = 1.0;
constexpr int kAffineSteps = 200;

struct AffinePair {
  Vector2d l_s, l_b, d_p, d_q;  // sphere branch, body branch, sphere offsets
};

AffinePair affine_pair() {
  const auto shape = heavy_dimer();
  AffinePair g;
  g.l_s = (2 * shape.radius - kOverlap) * Vector2d(std::cos(kBeta), std::sin(kBeta));
  g.d_p = {0.0, -shape.half_gap};
  g.d_q = {0.0, shape.half_gap};
  g.l_b = g.l_s - (g.d_q - g.d_p);
  return g;
}

// The pair with the lower sphere of p at x_sp; centres wrapped into the cell.
std::string write_affine_pair(const std::string& name, Vector2d x_sp) {
  const std::string dir = work_dir(name);
  const AffinePair g = affine_pair();
  const Vector2d c_p = x_sp - g.d_p, c_q = x_sp + g.l_s - g.d_q;
  const auto w = [](double x) { return fdem::wrap_periodic(x, kBox); };
  fdem::test::write_dimer_packing(dir, heavy_dimer(), kBox, kBox,
                                  {{w(c_p.x()), w(c_p.y()), M_PI / 2},
                                   {w(c_q.x()), w(c_q.y()), M_PI / 2}});
  return dir;
}

const char* kAffineScript = R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
compute s all fdem/stress/virial thickness 1
fix bx all fdem/biaxial stress s x erate ${rate} y erate -${rate} every 1000
fix rot all fdem/rotation 1000
fix mdump all fdem/dump ${steps} ${out}/dumps rotation rot thickness 1
run ${steps}
)";

// Sticking contact (μ = 10: the spring, ~100 N, stays far below μ F_n).
fdem::Contact run_affine(const std::string& packing, int nprocs) {
  const std::string out = packing + "_run" + std::to_string(nprocs);
  std::filesystem::remove_all(out);
  fdem::test::write_text(out + ".in", kAffineScript);
  auto vars = fdem::verify::run_vars(packing, out, {kKn, kKtOverKn, 0.0, 10.0, kDt});
  vars.insert(vars.end(), {{"rate", num(kRate)}, {"steps", std::to_string(kAffineSteps)}});
  const auto r = run_driver(out + ".in", vars, nprocs, out + ".log");
  fdem::verify::expect_ok(r);
  if (testing::Test::HasFatalFailure()) return {};
  const auto dump =
      fdem::read_contact_dump(out + "/dumps/" + fdem::contact_dump_name(kAffineSteps));
  EXPECT_EQ(dump.contacts.size(), 1u) << "expected exactly one contact";
  return dump.contacts.empty() ? fdem::Contact{} : dump.contacts[0];
}

Vector2d stretch(int moves) {
  return {std::pow(1 + kRate * kDt, moves), std::pow(1 - kRate * kDt, moves)};
}

struct AffineExpected {
  Vector2d n, t, l_b;  // normal p → q, tangent, body branch in the dump
  double fn, ft;       // on q along n and t
  double ft_sphere;    // what a code streaming spheres at their own centres would give
  double fn_sphere;    // the normal force of sphere centres stretched with the box
};

AffineExpected affine_expected() {
  const AffinePair g = affine_pair();
  const auto shape = heavy_dimer();
  AffineExpected e;
  e.l_b = stretch(kAffineSteps).cwiseProduct(g.l_b);
  const Vector2d l_s = e.l_b + g.d_q - g.d_p;
  e.n = l_s.normalized();
  e.t = perp(e.n);
  e.fn = kKn * (2 * shape.radius - l_s.norm());
  const Vector2d ds = stretch(kAffineSteps - 1) - Vector2d(1, 1);
  e.ft = -kKt * ds.cwiseProduct(g.l_b).dot(e.t);
  e.ft_sphere = -kKt * ds.cwiseProduct(g.l_s).dot(e.t);
  e.fn_sphere = kKn * (2 * shape.radius - stretch(kAffineSteps).cwiseProduct(g.l_s).norm());
  return e;
}

// Tolerance 1e-5 of the normal force: kn times the bodies' own motion (< 1.5e-12 m,
// below) is 4e-7 of F_n (measured 5e-7). 1e-3 of the tangential force, as for the discs:
// the spring sums the tangential parts of its increments about a normal that turns by
// Δ·t/|l_s| ≈ 5e-5 rad, which differs from projecting the sum on the last normal by
// ~(5e-5/2)·|Δ·n|/|Δ·t| ≈ 1e-4 of F_t (measured 1.07e-4); the bodies' own motion is
// 4e-6 of Δ·t.
TEST(ClumpKinematics, AffineSpringFollowsTheBodyCentresNotTheSphereCentres) {
  const AffineExpected e = affine_expected();
  ASSERT_GT(std::fabs(e.ft), 50.0);
  ASSERT_GT(std::fabs(e.ft - e.ft_sphere), 100 * 1e-3 * std::fabs(e.ft))
      << "the geometry must tell body centres from sphere centres";
  const fdem::Contact c = run_affine(write_affine_pair("clump_affine_inside", {0.04, 0.05}), 1);
  if (HasFatalFailure()) return;
  const Vector2d f = force_on(c, kQ);
  // The bodies are carried by the box and nothing else: the branch is s ⊙ l_b, but for
  // what the contact force itself does to them over t = 200 µs, at most F t²/(2m) each
  // (m = 5.5e7 kg, F ≤ kn δ0 = 2000 N: 7e-13 m), the branch 1.5e-12 m (measured 1.3e-12).
  const double m = fdem::read_packing(work_dir("clump_affine_inside"), {false}).grains[0].mass;
  const double t_run = kAffineSteps * kDt;
  const Vector2d branch = c.body_q == kQ ? c.branch : Vector2d(-c.branch);
  EXPECT_LT((branch - e.l_b).norm(), kKn * kOverlap * t_run * t_run / m)
      << "the bodies moved by themselves";
  EXPECT_NEAR(f.dot(e.n), e.fn, 1e-5 * e.fn)
      << "the overlap is not that of the centres stretched and the offsets rigid (spheres "
         "stretched with the box: " << e.fn_sphere << " N)";
  EXPECT_NEAR(f.dot(e.t), e.ft, 1e-3 * std::fabs(e.ft))
      << "the spring does not hold the affine displacement of the body centres (with "
         "sphere centres it would be " << e.ft_sphere << " N)";
  std::printf("[clump affine] F_n = %.6f N (kn delta = %.6f; stretched sphere centres "
              "%.6f), F_t = %.6f N (-kt xi, body centres: %.6f; sphere centres would give "
              "%.6f); branch moved %.2e m\n", f.dot(e.n), e.fn, e.fn_sphere, f.dot(e.t), e.ft,
              e.ft_sphere, (branch - e.l_b).norm());
}

// The contact point on the periodic corner: the lower sphere of p at −l_s/2, the upper
// sphere of q at +l_s/2 (both wrapped). Each dimer then straddles the y boundary (its
// contact sphere in another image than its centre: the streaming velocity of that
// sphere is the field at its centre's image next to it, ε̇ ⊙ (c + kL − lo)), and the pair
// straddles x; on 2 ranks also the sub-domain boundary. Same forces as inside to 1e-6 of
// F_n (what differs is the round-off of positions near 0 and near L).
TEST(ClumpKinematics, SameForcesInsideAndAcrossThePeriodicCorner) {
  const AffineExpected e = affine_expected();
  const fdem::Contact inside =
      run_affine(write_affine_pair("clump_affine_inside", {0.04, 0.05}), 1);
  if (HasFatalFailure()) return;
  const Vector2d fi = force_on(inside, kQ);
  const std::string across = write_affine_pair("clump_affine_across", -0.5 * affine_pair().l_s);
  for (int np : {1, 2}) {
    const fdem::Contact c = run_affine(across, np);
    if (HasFatalFailure()) return;
    const Vector2d fa = force_on(c, kQ);
    EXPECT_NEAR(fa.dot(e.n), fi.dot(e.n), 1e-6 * e.fn) << np << " ranks";
    EXPECT_NEAR(fa.dot(e.t), fi.dot(e.t), 1e-6 * e.fn) << np << " ranks";
    EXPECT_NEAR(fa.dot(e.t), e.ft, 1e-3 * std::fabs(e.ft)) << np << " ranks";
    std::printf("[clump affine] across the corner, %d rank(s): F_n = %.9f N, F_t = %.9f N "
                "(inside %.9f, %.9f)\n", np, fa.dot(e.n), fa.dot(e.t), fi.dot(e.n), fi.dot(e.t));
  }
}

// ---------------------------------------------------------------------------------------
// 3–5. Clumps turned by torques, no deformation.

const char* kSpinScript = R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
group gp id <> ${p_first} ${p_last}
group gq id <> ${q_first} ${q_last}
variable fxp atom -${Fp}*(y-${yp})/${hp}
variable fyp atom ${Fp}*(x-${xp})/${hp}
variable fxq atom -${Fq}*(y-${yq})/${hq}
variable fyq atom ${Fq}*(x-${xq})/${hq}
fix tp gp addforce v_fxp v_fyp 0
fix tq gq addforce v_fxq v_fyq 0
fix rot all fdem/rotation 10
fix mdump all fdem/dump ${every} ${out}/dumps rotation rot thickness 1
run ${steps}
)";

// A pure torque on one body: F ẑ × (x − c)/h on each of its spheres (tags first..last),
// all at distance h from the fixed centre c. (Fix multisphere misses the added force in
// the first half kick of a run, test_clump_rigid_body.cpp: the tests read the angles the
// bodies turned from the dumps instead of assuming them.)
struct Torque {
  int first = 0, last = 0;
  double F = 0.0, h = 1.0;
  Vector2d c{0, 0};
};

struct Sample {
  long step = 0;
  fdem::ContactList contacts;
  std::map<std::int64_t, fdem::GrainRecord> grains;  // by body id
};

std::vector<Sample> run_spin(const std::string& name, const std::string& packing, double mu,
                             const Torque& p, const Torque& q, int steps, int every, int np) {
  const std::string out = work_dir(name) + "_run" + std::to_string(np);
  std::filesystem::remove_all(out);
  fdem::test::write_text(out + ".in", kSpinScript);
  auto vars = fdem::verify::run_vars(packing, out, {kKn, kKtOverKn, 0.0, mu, kDt});
  for (const auto& [body, torque] : {std::pair{std::string("p"), p}, {std::string("q"), q}})
    vars.insert(vars.end(), {{body + "_first", std::to_string(torque.first)},
                             {body + "_last", std::to_string(torque.last)},
                             {"F" + body, num(torque.F)}, {"h" + body, num(torque.h)},
                             {"x" + body, num(torque.c.x())}, {"y" + body, num(torque.c.y())}});
  vars.insert(vars.end(), {{"steps", std::to_string(steps)}, {"every", std::to_string(every)}});
  const auto r = run_driver(out + ".in", vars, np, out + ".log");
  std::vector<Sample> samples;
  fdem::verify::expect_ok(r);
  if (testing::Test::HasFatalFailure()) return samples;
  for (int step = 0; step <= steps; step += every) {
    Sample s;
    s.step = step;
    s.contacts = fdem::read_contact_dump(out + "/dumps/" + fdem::contact_dump_name(step)).contacts;
    const std::string grains = out + "/dumps/" + fdem::grain_dump_name(step);
    for (const auto& g : fdem::read_grain_dump(grains).grains) s.grains[g.id] = g;
    samples.push_back(std::move(s));
  }
  return samples;
}

// Torque F·h per sphere for an angular acceleration α of a body of inertia I with n
// spheres at distance h: F = α I/(n h).
double torque_force(double alpha, double inertia, int n, double h) {
  return alpha * inertia / (n * h);
}

// The cell centre: on 2 ranks the sub-domain boundary x = 0.05 runs through the pair.
const Vector2d kCentre(0.05, 0.05);

// 3. Two dimers of separate circles (R = 3 mm) crossed about one common centre C: p with
// its circles at ±h_p = ±5 mm on x (θ = 0), q at ±h_q on y (θ = π/2),
// h_p² + h_q² = (2R − δ0)² (h_q = 3.31 mm), so each sphere of p touches each sphere of q
// with overlap δ0: four contacts, mirror-symmetric about both axes (no net force or
// torque on either body). Torques giving both the same angular acceleration (α I/(2h)
// per sphere, α = 5e5 rad/s²) turn both by the same θ(t) about C: the pair rotates
// rigidly, and the relative velocity of the two bodies at any point X vanishes,
// ω ẑ × (X − C) − ω ẑ × (X − C) = 0. The spring stays 0 and the overlaps δ0 (F_n = kn δ0)
// while the pair turns by 1 rad (2000 steps).
// A code that left out either rotation term of the contact velocity — the spheres'
// velocity about the body centre, ω ẑ × (x_s − c), or the contact point's about the
// sphere centre, ω ẑ × (X − x_s) — would see ±ω ẑ × l_s (l_s the sphere branch, along n),
// a spring of |l_s| θ = (2R − δ0) θ and F_t = kt (2R − δ0) θ ≈ 1.8e6 N after 1 rad (it
// would slide: μ = 0.5 caps it at 1000 N, still 1e12 times the tolerance below). The arms
// are unequal so that the test also sees a pair that does not turn as one: a relative
// turn Δθ moves q against p at X by Δθ ẑ × (X − C), whose tangential part (X − C)·n =
// (h_q² − h_p²)/(2 |l_s|) = −1.2 mm times Δθ (with equal arms it would only change the
// overlaps).
// Tolerance: round-off of the velocities (~1e-16 of ω |l_s|) summed over the steps, 1e-9
// of kt (2R − δ0) θ; the two turns equal to 1e-12; the overlap to 1e-9 (positions near
// 0.05 m round to 1e-17 m, 2e-12 of δ0).
TEST(ClumpKinematics, RigidlyCoRotatingPairKeepsAZeroSpring) {
  const double R = 3e-3, l = 2 * R - kOverlap, hp = 5e-3, hq = std::sqrt(l * l - hp * hp);
  const std::string pk = work_dir("clump_cross_packing");
  fdem::test::write_clump_packing(
      pk, kBox, kBox,
      {{{{{-hp, 0.0}, R}, {{hp, 0.0}, R}}, kCentre.x(), kCentre.y(), 0.0},
       {{{{-hq, 0.0}, R}, {{hq, 0.0}, R}}, kCentre.x(), kCentre.y(), M_PI / 2}},
      1.0, kDensity);
  const fdem::Packing packing = fdem::read_packing(pk, {false});
  const int steps = 2000, every = 200;
  const double alpha = 2.0 / std::pow(steps * kDt, 2);  // θ = ½ α t² → 1 rad
  const double Fp = torque_force(alpha, packing.grains[0].inertia, 2, hp);
  const double Fq = torque_force(alpha, packing.grains[1].inertia, 2, hq);
  const double fn = kKn * kOverlap, spring_ref = kKt * l;
  for (int np : {1, 2}) {
    const auto s = run_spin("clump_cross", pk, 0.5, {1, 2, Fp, hp, kCentre},
                            {3, 4, Fq, hq, kCentre}, steps, every, np);
    if (HasFatalFailure()) return;
    ASSERT_EQ(s.size(), static_cast<std::size_t>(steps / every + 1));
    double worst_ft = 0, worst_fn = 0, worst_turn = 0;
    for (const Sample& x : s) {
      ASSERT_EQ(x.contacts.size(), 4u) << "step " << x.step << ", " << np << " ranks";
      const double theta_p = x.grains.at(kP).rotation, theta_q = x.grains.at(kQ).rotation;
      EXPECT_NEAR(theta_q, theta_p, 1e-12 * theta_p)
          << "step " << x.step << ": the same angular acceleration, the same turn";
      if (theta_p > 0) worst_turn = std::max(worst_turn, std::fabs(theta_q / theta_p - 1));
      for (const fdem::Contact& c : x.contacts) {
        const double ft = c.force.dot(perp(c.normal)), fn_c = c.force.dot(c.normal);
        EXPECT_LE(std::fabs(ft), 1e-9 * spring_ref * theta_p)
            << "step " << x.step << ", " << np << " ranks: the rigidly turning pair loads "
               "its spring";
        EXPECT_NEAR(fn_c, fn, 1e-9 * fn) << "step " << x.step << ", " << np << " ranks";
        if (theta_p > 0) worst_ft = std::max(worst_ft, std::fabs(ft) / (spring_ref * theta_p));
        worst_fn = std::max(worst_fn, std::fabs(fn_c / fn - 1));
      }
    }
    const double turned = s.back().grains.at(kP).rotation;
    EXPECT_GT(turned, 0.9) << "the pair should have turned by ~1 rad";
    std::printf("[clump co-rotation] %d rank(s): turned %.6f rad (max |theta_q/theta_p - 1| = "
                "%.1e); max |F_t| / (kt |l_s| theta) = %.2e; max |F_n/(kn delta0) - 1| = %.2e; "
                "F_t a wrong lever arm would give: %.4g N\n", np, turned, worst_turn, worst_ft,
                worst_fn, spring_ref * turned);
  }
}

// 4. Gears: two heavy dimers (R = 3.25 mm, a = 2 mm) lying on the x axis, centres
// c_p = C − (d_c, 0), c_q = C + (d_c, 0), d_c = a + R − δ0/2: the right sphere of p
// touches the left sphere of q at C. Each body turns about its fixed centre, ω_p, ω_q;
// the relative velocity of the bodies at a point X is
//     v = ω_q ẑ × (X − c_q) − ω_p ẑ × (X − c_p);
// at the contact point X ≈ C, v = −(ω_p + ω_q) d_c ŷ: tangential (t = ẑ × n ≈ ŷ), so the
// spring of q relative to p is ξ = −(θ_p + θ_q) d_c ŷ, and the force on q is
//     F·t = kt d_c (θ_p + θ_q).
// - Rolling, ω_q = −ω_p (torques ±τ): the configuration stays mirror-symmetric about the
//   line x = C_x, the contact point stays on it and the relative velocity there is
//   normal: no slip, F_t = 0 at any angle. Tolerance 1e-9 of kt d_c (|θ_p| + |θ_q|)
//   (round-off, as for the co-rotating pair).
// - Not rolling, ω_q = ω_p (the same torque): F·t = kt d_c (θ_p + θ_q), 3.1e4 N after
//   θ = 0.01 rad each (μ = 100: it sticks). Tolerance 1e-4: v is uniform (v = ω ẑ ×
//   (c_p − c_q) everywhere), so the only approximation is the normal's tilt φ ≈ −(a/R) θ
//   (the spheres move by ±a sin θ in y), the spring growing with cos φ (φ²/6 ≈ 6e-6), and
//   the bodies' motion under the contact forces (3e-6 of ξ). A code without the spheres'
//   velocity about their body centre would give kt (R − δ0/2) (θ_p + θ_q), 38 % less.
// The angle stays small because the spheres are not centred on the bodies: rolling
// thins the overlap by 2a (1 − cos θ) = 2e-7 m, not rolling by ≈ (a + a²/R) θ² = 3e-7 m
// (of δ0 = 5 µm).
TEST(ClumpKinematics, ClumpsRollingWithoutSlipKeepAZeroSpringSlidingOnesLoadIt) {
  const auto shape = heavy_dimer();
  const double a = shape.half_gap, R = shape.radius, d_c = a + R - 0.5 * kOverlap;
  const Vector2d c_p = kCentre - Vector2d(d_c, 0), c_q = kCentre + Vector2d(d_c, 0);
  const std::string pk = work_dir("clump_gears_packing");
  fdem::test::write_dimer_packing(pk, shape, kBox, kBox,
                                  {{c_p.x(), c_p.y(), 0.0}, {c_q.x(), c_q.y(), 0.0}});
  const fdem::Packing packing = fdem::read_packing(pk, {false});
  const int steps = 1000, every = 100;
  const double alpha = 2 * 0.01 / std::pow(steps * kDt, 2);  // θ → 0.01 rad
  const double F = torque_force(alpha, packing.grains[0].inertia, 2, a);
  for (int np : {1, 2}) {
    for (const bool rolling : {true, false}) {
      const auto s = run_spin(rolling ? "clump_gears_rolling" : "clump_gears_sliding", pk,
                              100.0, {1, 2, F, a, c_p}, {3, 4, rolling ? -F : F, a, c_q}, steps,
                              every, np);
      if (HasFatalFailure()) return;
      ASSERT_EQ(s.size(), static_cast<std::size_t>(steps / every + 1));
      double worst = 0;
      for (const Sample& x : s) {
        ASSERT_EQ(x.contacts.size(), 1u) << "step " << x.step;
        const fdem::Contact& c = x.contacts[0];
        const double theta_p = x.grains.at(kP).rotation, theta_q = x.grains.at(kQ).rotation;
        const Vector2d n = normal_towards(c, kQ);
        const double ft = force_on(c, kQ).dot(perp(n));
        const double ref = kKt * d_c * (std::fabs(theta_p) + std::fabs(theta_q));
        if (rolling) {
          EXPECT_NEAR(theta_q, -theta_p, 1e-12 * std::fabs(theta_p)) << "step " << x.step;
          EXPECT_LE(std::fabs(ft), 1e-9 * ref)
              << "step " << x.step << ", " << np << " ranks: rolling without slip loads the spring";
          if (ref > 0) worst = std::max(worst, std::fabs(ft) / ref);
        } else {
          const double expected = kKt * d_c * (theta_p + theta_q);
          EXPECT_NEAR(ft, expected, 1e-4 * std::fabs(expected))
              << "step " << x.step << ", " << np << " ranks";
          if (expected != 0) worst = std::max(worst, std::fabs(ft / expected - 1));
        }
      }
      const auto& last = s.back();
      const double theta_p = last.grains.at(kP).rotation, theta_q = last.grains.at(kQ).rotation;
      EXPECT_GT(theta_p, 0.009) << "p should have turned by ~0.01 rad";
      const fdem::Contact& c = last.contacts[0];
      const double ft = force_on(c, kQ).dot(perp(normal_towards(c, kQ)));
      std::printf("[clump gears] %s, %d rank(s): theta_p = %.6e, theta_q = %.6e rad; F_t = %.6g "
                  "N (kt d_c (theta_p + theta_q) = %.6g N; sphere lever arm would give %.6g N); "
                  "max deviation %.2e %s\n", rolling ? "rolling" : "same sense", np, theta_p,
                  theta_q, ft, kKt * d_c * (theta_p + theta_q),
                  kKt * (R - 0.5 * kOverlap) * (theta_p + theta_q), worst,
                  rolling ? "of kt d_c (|theta_p| + |theta_q|)" : "relative");
    }
  }
}

// 5. A dumbbell p (circles R_p = 2.5 mm at ±a, a = 4 mm) spun about a hub: a clump q of
// three circles, one of radius R_h = a − R_p + δ0 at q's centre of mass, which sits on
// p's centre C, and two of 3 mm at ±12 mm (out of p's reach, 6.5 mm). Each sphere of p
// stays at distance a from the hub's centre whatever p's angle θ, so both contacts keep
// the overlap δ0 and F_n = kn δ0 while their normals turn with p, n = −s (cos θ, sin θ)
// (s = ±1 the sphere's side). A torque on p (α = 5e5 rad/s², θ → 1 rad in 2000 steps)
// makes p's contact points move at ω ρ (ρ = R_h − δ0/2) relative to the hub: the spring
// loads to μ F_n / kt = 3.3 µm (θ = 2.2e-3 rad, ~100 steps), then slides. Sliding, the
// force on the hub is
//     F = F_n n − sgn(ω) μ F_n t,   t = ẑ × n,
// the friction along p's motion: |F_t| = μ F_n, perpendicular to the current normal.
// The history model projects the spring on the tangent plane of the current normal every
// step; without it the spring would keep a normal part ~|ξ|/ρ ≈ 2e-3 of itself, which
// the normal component F·n would show (1e-3 of F_n). The contacts' net force and torque
// on the hub vanish about its centre of mass (the circle at it does not move), p's
// friction torque (3 N m) is 1e-8 of the driving torque.
// In the plane, F = (F·n) n + (F·t) t with n and δ from the dumped body positions and
// angles, independent of the pair style's own normal: F·n = kn δ says the spring has no
// part along the current normal (F_t ⊥ n), F·t = −μ (F·n) that it sits at the limit and
// points along p's motion (ω > 0) after the normal has turned.
// Tolerances: F·n = kn δ to 1e-9 (δ from dumped positions, 17 digits: 1e-17 m, 2e-12 of
// δ0; measured 1.9e-12); F·t = −μ F·n to 1e-12 (the spring is rescaled to the limit, as
// in test_coulomb_friction.cpp; the two normals differ by ~1e-17 m / a ≈ 3e-15 rad).
TEST(ClumpKinematics, SlidingAtTheCoulombLimitTurnsWithTheNormal) {
  const double Rp = 2.5e-3, a = 4e-3, Rh = a - Rp + kOverlap, mu = 0.5;
  const std::vector<fdem::Circle> dumbbell = {{{-a, 0.0}, Rp}, {{a, 0.0}, Rp}};
  const std::vector<fdem::Circle> hub = {
      {{0.0, 0.0}, Rh}, {{-12e-3, 0.0}, 3e-3}, {{12e-3, 0.0}, 3e-3}};
  const std::string pk = work_dir("clump_hub_packing");
  fdem::test::write_clump_packing(pk, kBox, kBox,
                                  {{dumbbell, kCentre.x(), kCentre.y(), 0.0},
                                   {hub, kCentre.x(), kCentre.y(), M_PI / 2}},
                                  1.0, kDensity);
  const fdem::Packing packing = fdem::read_packing(pk, {false});
  const int steps = 2000, every = 100;
  const double alpha = 2.0 / std::pow(steps * kDt, 2);
  const double F = torque_force(alpha, packing.grains[0].inertia, 2, a);
  const double fn0 = kKn * kOverlap;
  for (int np : {1, 2}) {
    const auto s = run_spin("clump_hub", pk, mu, {1, 2, F, a, kCentre}, {3, 5, 0.0, 1.0, kCentre},
                            steps, every, np);
    if (HasFatalFailure()) return;
    ASSERT_EQ(s.size(), static_cast<std::size_t>(steps / every + 1));
    int sliding = 0, first = -1;
    double worst_n = 0, worst_t = 0;
    Vector2d n_first(0, 0), n_last(0, 0);
    for (std::size_t k = 0; k < s.size(); ++k) {
      const Sample& x = s[k];
      ASSERT_EQ(x.contacts.size(), 2u) << "step " << x.step;
      const fdem::GrainRecord& gp = x.grains.at(kP);
      const fdem::GrainRecord& gq = x.grains.at(kQ);
      for (const fdem::Contact& c : x.contacts) {
        // The contact's sphere of p (tag 1: s = −1, tag 2: s = +1) from the dumped body.
        const std::int64_t tag = c.body_p == kP ? c.sphere_p : c.sphere_q;
        ASSERT_TRUE(tag == 1 || tag == 2) << tag;
        const Vector2d x_s = Vector2d(gp.x, gp.y) + rotated({tag == 1 ? -a : a, 0.0}, gp.angle);
        const Vector2d hub_centre(gq.x, gq.y);
        const Vector2d n = (hub_centre - x_s).normalized();
        const Vector2d t = perp(n);
        const double fn = kKn * (Rp + Rh - (hub_centre - x_s).norm());
        const Vector2d f = force_on(c, kQ);
        EXPECT_NEAR(normal_towards(c, kQ).dot(n), 1.0, 1e-12) << "step " << x.step;
        const double f_n = f.dot(n), f_t = f.dot(t);  // F = f_n n + f_t t
        const bool slip = std::fabs(f_t) >= mu * f_n * (1 - 1e-9);
        if (!slip) {
          EXPECT_LT(first, 0) << "contact stuck again at step " << x.step;
          continue;
        }
        if (first < 0) first = static_cast<int>(k);
        ++sliding;
        if (tag == 2) {
          if (n_first.isZero()) n_first = n;
          n_last = n;
        }
        EXPECT_NEAR(f_n, fn, 1e-9 * fn0)
            << "step " << x.step << ": the normal force is not kn delta (the spring leaks into "
               "the normal?)";
        EXPECT_NEAR(f_t, -mu * f_n, 1e-12 * mu * f_n)
            << "step " << x.step << ": the friction is not mu F_n along p's motion";
        worst_n = std::max(worst_n, std::fabs(f_n / fn - 1));
        worst_t = std::max(worst_t, std::fabs(f_t / (mu * f_n) + 1));
      }
    }
    // Slip starts after ~95 steps (θ = 2.2e-3 rad): sliding from step 100 or 200 on, and
    // never sticking again.
    EXPECT_TRUE(first == 1 || first == 2) << "first sliding sample " << first;
    EXPECT_EQ(sliding, 2 * (static_cast<int>(s.size()) - first));
    const double turned = std::atan2(n_first.x() * n_last.y() - n_first.y() * n_last.x(),
                                     n_first.dot(n_last));
    EXPECT_GT(turned, 0.8) << "the normal should have turned by ~1 rad";
    std::printf("[clump sliding] %d rank(s): %d sliding samples of 2 contacts, the normal "
                "turned by %.4f rad; max |F.n/(kn delta) - 1| = %.1e, max |F.t/(-mu F.n) - 1| "
                "= %.1e\n", np, sliding / 2, turned, worst_n, worst_t);
  }
}

}  // namespace
