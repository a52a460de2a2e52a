// The loading paths of fix fdem/biaxial against limit cases known in advance
// (docs/verification.md, "Loading paths"), on a hexagonal lattice of equal discs, spacing
// a, overlap δ, at rest: every disc is a centre of symmetry of the lattice, so an affine
// deformation keeps every force balanced, and at small strain the response is the
// lattice's linear elasticity (friction never reached). Per disc three contacts, cell
// area √3/2 a², relative displacement a ε·n of a contact of normal n; with the normal and
// tangential springs k_n, k_t:
//   σ = (a² / (2 V)) Σ_6 [(k_n − k_t)(n·εn) n⊗n + k_t (εn)⊗n],  V = √3/2 a² t,
// and over the six hexagonal directions Σ n⊗n = 3 I, Σ n⊗n⊗n⊗n = 3/4 (δδ + δδ + δδ): the
// lattice is isotropic. Under pure shear (ε_xx = −ε_yy, constant area) Δp = 0 and
//   Δq = Δ(σyy − σxx)/2 = (√3/2)(k_n + k_t)/t · ε_a.
//   - undrained (x undrained, y at a constant rate): ε_v stays at round-off (< 1e-9),
//     q/ε_a is the lattice's shear stiffness, p stays at p0;
//   - undrained strain cycles: the elastic loop has no area (damping ratio ≈ 0), p comes
//     back to p0 (no excess pore pressure), q's amplitude is the stiffness times A;
//   - contradictory axes are refused at the fix command, before any step, naming them.
#include "run_helpers.h"
#include "test_packing.h"
#include "verification_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace {

using fdem::test::PlacedDisc;
using fdem::test::run_driver;
using fdem::test::work_dir;

constexpr double kKn = 4e8, kKtOverKn = 0.75, kDt = 1e-7, kRate = 1.0;
constexpr double kSpacing = 0.01, kOverlap = 1e-5;
const double kShearStiffness = std::sqrt(3.0) / 2 * (kKn + kKtOverKn * kKn) / 1.0;  // t = 1 m

std::string lattice_packing() {
  const double r = 0.5 * (kSpacing + kOverlap), h = kSpacing * std::sqrt(3.0) / 2;
  const int nx = 4, ny = 4;  // an even number of rows: periodic in y
  std::vector<PlacedDisc> discs;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) discs.push_back({(i + 0.25 + 0.5 * (j % 2)) * kSpacing, (j + 0.5) * h, r});
  const std::string pk = work_dir("loading_hex_packing");
  fdem::test::write_disc_packing(pk, nx * kSpacing, ny * h, discs);
  return pk;
}

// The lattice, then `fix b all fdem/biaxial stress sv AXES every 1`, its strains and the
// stress in CSV every 50 steps, `steps` steps.
std::string script(const std::string& axes, long steps) {
  return "variable scripts index input_scripts\n"
         "include ${scripts}/in.fdem_defaults\n"
         "include ${scripts}/in.fdem_setup\n"
         "compute s all fdem/stress\n"
         "compute sv all fdem/stress/virial\n"
         "print \"BEFORE_FIX\"\n"
         "fix b all fdem/biaxial stress sv " + axes + " every 1\n"
         "fix c all fdem/csv 50 ${out}/path.csv step step eps_a f_b[6] eps_v f_b[7] sxx c_s[1] syy c_s[2]\n"
         "run " + std::to_string(steps) + "\n";
}

fdem::test::RunResult run(const std::string& name, const std::string& axes, long steps) {
  const std::string out = work_dir("loading_" + name);
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  fdem::test::write_text(out + ".in", script(axes, steps));
  // μ = 0.5 throughout: the tangential forces (k_t a ε ≈ 0.03 k_n δ) stay far below μ f_n.
  return run_driver(out + ".in", fdem::verify::run_vars(lattice_packing(), out, {kKn, kKtOverKn, 0.0, 0.5, kDt}), 1,
                    out + ".log");
}

double value(const fdem::CsvTable& t, std::size_t row, const std::string& column) {
  return t.rows.at(row).at(t.column(column));
}

}  // namespace

TEST(LoadingPaths, UndrainedHexLatticeKeepsItsAreaAndShearsIsotropically) {
  const double eps_end = 2e-4;
  const auto r = run("undrained", "x undrained y erate -1", std::lround(eps_end / (kRate * kDt)));
  ASSERT_NO_FATAL_FAILURE(fdem::verify::expect_ok(r));
  const fdem::CsvTable t = fdem::test::read_output_csv(work_dir("loading_undrained") + "/path.csv");
  ASSERT_GT(t.rows.size(), 10u);
  const double p0 = 0.5 * (value(t, 0, "sxx") + value(t, 0, "syy"));
  EXPECT_NEAR(p0, std::sqrt(3.0) * kKn * kOverlap / kSpacing, 1e-6 * p0);  // the Love–Weber stress
  // The contact forces of a row are those of its step, computed before the step's box
  // move: q may trail G ε_a by up to one step of strain, rate·dt. Beyond that, only the
  // geometric terms of the prestress (δ/a = 1e-3) and of the strain itself (2e-4).
  const auto q_of = [&](std::size_t i) { return 0.5 * (value(t, i, "syy") - value(t, i, "sxx")); };
  double worst_ev = 0.0, worst_q = 0.0, worst_p = 0.0;
  for (std::size_t i = 1; i < t.rows.size(); ++i) {
    const double eps_a = value(t, i, "eps_a"), p = 0.5 * (value(t, i, "sxx") + value(t, i, "syy"));
    worst_ev = std::max(worst_ev, std::fabs(value(t, i, "eps_v")));
    const double lag = kShearStiffness * kRate * kDt;
    worst_q = std::max(worst_q, (std::fabs(q_of(i) - kShearStiffness * eps_a) - lag) / (kShearStiffness * eps_a));
    worst_p = std::max(worst_p, std::fabs(p - p0) / q_of(i));
  }
  const std::size_t last = t.rows.size() - 1;
  const double stiffness = (q_of(last) - q_of(1)) / (value(t, last, "eps_a") - value(t, 1, "eps_a"));
  EXPECT_LT(worst_ev, 1e-9);
  EXPECT_LT(worst_q, 3e-3);
  EXPECT_NEAR(stiffness, kShearStiffness, 3e-3 * kShearStiffness);
  EXPECT_LT(worst_p, 2e-3);
  std::printf("[loading] undrained hexagonal lattice: |eps_v| <= %.1e, dq/deps_a = %.6g Pa (analytic %.6g), "
              "q within %.1e of G eps_a past one step's lag, |p - p0|/q <= %.1e\n", worst_ev, stiffness,
              kShearStiffness, worst_q, worst_p);
}

TEST(LoadingPaths, ElasticLatticeCyclesHaveNoDampingAndNoExcessPorePressure) {
  const double amplitude = 1e-4;
  const int cycles = 2;
  const std::string file = work_dir("loading_cyclic") + "/cycles.csv";
  const long steps = std::lround(cycles * 4 * amplitude / (kRate * kDt)) + 20;
  const auto r = run("cyclic", "x undrained y cyclic 1 1e-4 2 " + file, steps);
  ASSERT_NO_FATAL_FAILURE(fdem::verify::expect_ok(r));
  const fdem::CsvTable t = fdem::test::read_output_csv(file);
  ASSERT_EQ(t.rows.size(), 2u);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double q_amplitude = 0.5 * (value(t, i, "q_max") - value(t, i, "q_min"));
    EXPECT_NEAR(q_amplitude, kShearStiffness * amplitude, 5e-3 * kShearStiffness * amplitude);
    EXPECT_LT(std::fabs(value(t, i, "damping_ratio")), 1e-3);
    EXPECT_LT(std::fabs(value(t, i, "excess_pore_pressure")), 1e-3 * q_amplitude);
    EXPECT_LT(std::fabs(value(t, i, "eps_v")), 1e-9);
    EXPECT_NEAR(value(t, i, "eps_a_max"), amplitude, kRate * kDt * 2);
    std::printf("[loading] elastic cycle %zu: damping ratio %.2e, excess pore pressure %.3g Pa of q %.4g Pa\n",
                i + 1, value(t, i, "damping_ratio"), value(t, i, "excess_pore_pressure"), q_amplitude);
  }
}

TEST(LoadingPaths, ContradictoryAxesAreRefusedAtTheFixCommand) {
  const std::pair<const char*, const char*> cases[] = {
      {"x undrained y undrained", "x undrained and y undrained: one axis keeps the area for the other"},
      {"x stress 1e5 y cyclic 1 0 2 c.csv", "cyclic strain amplitude 0 must be in (0, 1)"},
      {"x stress 1e5 y cyclic 1 -1e-3 2 c.csv", "cyclic strain amplitude -0.001 must be in (0, 1)"},
      {"x stress 1e5 y cyclic 1 1e-4 0 c.csv", "number of cycles 0 must be >= 1"},
      {"x undrained y cyclic -1 1e-4 2 c.csv", "y cyclic: the strain rate -1 must be > 0"},
      {"x cyclic 1 1e-4 2 c.csv y erate -1", "axis x: cyclic is for the axial axis y only"},
      {"x undrained y cyclic 1 1e-4 2 /nonexistent_fdem_dir/c.csv", "/nonexistent_fdem_dir/c.csv"},
      {"x undrained", "both 'x' and 'y' must be given"}};
  int k = 0;
  for (const auto& [axes, message] : cases) {
    const auto r = run("refused_" + std::to_string(k++), axes, 10);
    EXPECT_NE(r.exit_code, 0) << axes;
    EXPECT_NE(r.output.find(message), std::string::npos) << axes << ":\n" << r.output;
    const std::size_t fix = r.output.find("BEFORE_FIX");
    ASSERT_NE(fix, std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("Setting up run", fix), std::string::npos) << axes << ": a step ran\n" << r.output;
  }
}
