// Contact kinematics in the deforming periodic cell (docs/verification.md, "Affine
// kinematics"). Two discs in contact are carried by a prescribed homogeneous deformation
// of the box (fix fdem/biaxial, both axes at a given strain rate) with no peculiar
// motion: they are made so heavy (density 1e12 kg/m³) that their contact forces move
// them by less than 1e-12 m during the test. The contact must then see exactly the
// affine relative motion of the two centres, Δ = (s − 1) ⊙ l (l the branch vector, s
// the box stretch per axis):
//   - overlap  δ = 2R − |s ⊙ l|            → normal force  kn δ
//   - tangential spring  ξ = Δ − (Δ·n) n   → tangential force  −kt ξ on the moving disc
//   - normal dashpot on the affine normal velocity ε̇ ⊙ l · n (seen in the pair virial)
// and the same forces whether the pair sits inside the cell or straddles a periodic
// boundary (and an MPI sub-domain boundary on 2 ranks).
#include "run_helpers.h"
#include "test_packing.h"

#include "core/micro_dump.h"
#include "core/periodic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>

namespace {

using fdem::test::run_driver;
using fdem::test::work_dir;

constexpr double kRadius = 5e-3;
constexpr double kOverlap = 5e-6;
constexpr double kAngle = M_PI / 6;  // branch direction: tangential and normal affine parts
constexpr double kBox = 0.1;
constexpr double kKn = 4e8, kKt = 0.75 * kKn;
constexpr double kRate = 1.0;  // x stretches, y shortens at 1 /s
constexpr double kDt = 1e-6;
constexpr int kSteps = 200;
constexpr double kDensity = 1e12;

struct PairPlacement {
  double px, py;  // centre of disc p; q = p + l, both wrapped into the cell
};

// The two discs' branch vector before the deformation.
Eigen::Vector2d branch() {
  const double l = 2 * kRadius - kOverlap;
  return {l * std::cos(kAngle), l * std::sin(kAngle)};
}

std::string write_pair(const std::string& name, PairPlacement at) {
  const std::string dir = work_dir(name);
  const Eigen::Vector2d l = branch();
  const auto in_cell = [](double x) { return fdem::wrap_periodic(x, kBox); };
  fdem::test::write_disc_packing(dir, kBox, kBox,
                                 {{in_cell(at.px), in_cell(at.py), kRadius},
                                  {in_cell(at.px + l.x()), in_cell(at.py + l.y()), kRadius}},
                                 1.0, kDensity);
  return dir;
}

const char* kScript = R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
# Sticking contact: the test is about the spring, not about sliding.
fix mat_mu all property/global coefficientFriction peratomtypepair 1 10
compute s all fdem/stress/virial thickness 1
fix bx all fdem/biaxial stress s x erate ${rate} y erate -${rate} every 1000
fix rot all fdem/rotation 1000
fix mdump all fdem/dump ${steps} ${out}/dumps rotation rot thickness 1
thermo_style custom step c_s[1] c_s[2]
thermo_modify format float %.17g
thermo ${steps}
run ${steps}
)";

struct Measured {
  fdem::Contact contact;
  double sxx = 0.0, syy = 0.0;
};

Measured run_pair(const std::string& packing, int nprocs, double gamma_n) {
  const std::string out = packing + "_run" + std::to_string(nprocs);
  std::filesystem::remove_all(out);
  const std::string script = out + ".in";
  fdem::test::write_text(script, kScript);
  const auto r = run_driver(script,
                            {{"packing", packing}, {"out", out}, {"dt", std::to_string(kDt)},
                             {"kn", std::to_string(kKn)}, {"gamma_n", std::to_string(gamma_n)},
                             {"rate", std::to_string(kRate)},
                             {"steps", std::to_string(kSteps)}},
                            nprocs, out + ".log");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  Measured m;
  const auto dump = fdem::read_contact_dump(out + "/dumps/" + fdem::contact_dump_name(kSteps));
  EXPECT_EQ(dump.contacts.size(), 1u) << "expected exactly one contact";
  if (!dump.contacts.empty()) m.contact = dump.contacts[0];
  // The thermo line of the last step: the pair virial of that step's forces.
  std::smatch s;
  const std::regex thermo_line("\\n\\s*" + std::to_string(kSteps) + "\\s+(\\S+)\\s+(\\S+)\\s*\\n");
  if (std::regex_search(r.output, s, thermo_line)) {
    m.sxx = std::stod(s[1]);
    m.syy = std::stod(s[2]);
  } else {
    ADD_FAILURE() << "no thermo line of the last step in\n" << r.output;
  }
  return m;
}

// Box stretch per axis after `moves` box moves L ← L (1 + rate dt). The box moves at the
// end of every step, after the step's forces: the forces of step N see N − 1 moves, and
// the contact dump of step N (written after the move) sees N moves of the positions but
// the spring of step N's force, N − 1 moves.
Eigen::Vector2d stretch(int moves) {
  return {std::pow(1 + kRate * kDt, moves), std::pow(1 - kRate * kDt, moves)};
}

struct Expected {
  Eigen::Vector2d n, t;  // unit normal p → q and tangent after the deformation
  double fn, ft;         // force on q along n (repulsive > 0) and along t
};

Expected expected_elastic(int moves_positions, int moves_spring) {
  const Eigen::Vector2d l0 = branch();
  const Eigen::Vector2d l1 = stretch(moves_positions).cwiseProduct(l0);
  Expected e;
  e.n = l1.normalized();
  e.t = {-e.n.y(), e.n.x()};
  e.fn = kKn * (2 * kRadius - l1.norm());
  // Spring of q relative to p: the affine displacement, projected on the tangent plane
  // (the normal turns by ~1e-4 rad: its effect on the projection is second order).
  const Eigen::Vector2d d = stretch(moves_spring).cwiseProduct(l0) - l0;
  e.ft = -kKt * d.dot(e.t);
  return e;
}

// The contact as the dump of the last step records it.
Expected expected_in_dump() { return expected_elastic(kSteps, kSteps - 1); }

TEST(AffineKinematics, TangentialSpringEqualsAffineTangentialDisplacement) {
  const Expected e = expected_in_dump();
  ASSERT_GT(std::fabs(e.ft), 100.0);  // the deformation does shear the contact
  const Measured m = run_pair(write_pair("pair_inside", {0.04, 0.05}), 1, 0.0);
  const Eigen::Vector2d f = m.contact.force;
  const double sign = m.contact.body_p == 1 ? 1.0 : -1.0;  // force on the disc at p + l
  EXPECT_NEAR(sign * f.dot(e.n), e.fn, 1e-3 * e.fn);
  EXPECT_NEAR(sign * f.dot(e.t), e.ft, 1e-3 * std::fabs(e.ft))
      << "the tangential spring does not hold the affine relative displacement";
}

TEST(AffineKinematics, SameForcesInsideAndAcrossThePeriodicBoundary) {
  const Expected e = expected_in_dump();
  const Measured inside = run_pair(write_pair("pair_inside", {0.04, 0.05}), 1, 0.0);
  // The pair's midpoint on the periodic corner: q sits across both boundaries from p.
  const Eigen::Vector2d l = branch();
  const std::string across = write_pair("pair_across", {-0.5 * l.x(), -0.5 * l.y()});
  for (int np : {1, 2}) {
    const Measured m = run_pair(across, np, 0.0);
    const double sign_in = inside.contact.body_p == 1 ? 1.0 : -1.0;
    const double sign = m.contact.body_p == 1 ? 1.0 : -1.0;
    const Eigen::Vector2d fi = sign_in * inside.contact.force, fa = sign * m.contact.force;
    EXPECT_NEAR(fa.dot(e.n), fi.dot(e.n), 1e-6 * e.fn) << np << " ranks";
    EXPECT_NEAR(fa.dot(e.t), fi.dot(e.t), 1e-6 * e.fn) << np << " ranks";
    EXPECT_NEAR(fa.dot(e.t), e.ft, 1e-3 * std::fabs(e.ft)) << np << " ranks";
  }
}

// With a normal dashpot, the force of the step (the pair virial that compute
// fdem/stress/virial reads) holds −γn m_eff v_n, v_n = (ε̇ ⊙ l)·n the affine separation
// rate, and the tangential dashpot −γt m_eff v_t; inside the cell and across the boundary
// alike (a wrong image velocity would give a dashpot force of the box-length rate,
// ~1e4 times larger).
TEST(AffineKinematics, DashpotsSeeTheAffineVelocityInsideAndAcrossTheBoundary) {
  const double gamma = 4e-3;  // 1/s: heavy discs, so m_eff γ v is comparable to kn δ
  const double mass = M_PI * kRadius * kRadius * kDensity, meff = 0.5 * mass;
  // The last step's force: positions and spring after kSteps − 1 moves; its velocities
  // carry the rates of the move before it (branch after kSteps − 2 moves).
  const Expected e = expected_elastic(kSteps - 1, kSteps - 1);
  const Eigen::Vector2d l1 = stretch(kSteps - 1).cwiseProduct(branch());
  const Eigen::Vector2d rate(kRate, -kRate);
  const Eigen::Vector2d v_rel = rate.cwiseProduct(stretch(kSteps - 2).cwiseProduct(branch()));
  const double fn = e.fn - gamma * meff * v_rel.dot(e.n);
  const double ft = e.ft - gamma * meff * v_rel.dot(e.t);
  ASSERT_GT(std::fabs(gamma * meff * v_rel.dot(e.n)), 0.1 * e.fn);
  const Eigen::Vector2d force = fn * e.n + ft * e.t;  // on q
  // Love–Weber, one contact: σ = (1/A) f ⊗ l, f on q (compression positive).
  const Eigen::Vector2d box = kBox * stretch(kSteps - 1);
  const double area = box.x() * box.y();
  const double sxx = force.x() * l1.x() / area, syy = force.y() * l1.y() / area;
  const Eigen::Vector2d l = branch();
  for (const auto& [name, at] :
       {std::pair{std::string("pair_inside"), PairPlacement{0.04, 0.05}},
        std::pair{std::string("pair_across"), PairPlacement{-0.5 * l.x(), -0.5 * l.y()}}}) {
    const Measured m = run_pair(write_pair(name, at), 1, gamma);
    EXPECT_NEAR(m.sxx, sxx, 1e-4 * std::fabs(sxx)) << name;
    EXPECT_NEAR(m.syy, syy, 1e-4 * std::fabs(syy)) << name;
  }
}

}  // namespace
