// Energy conservation of frictionless, undamped contacts (docs/verification.md, "Energy
// conservation").
//
// 36 discs on a jittered hexagonal lattice with slightly random radii, in a fixed
// periodic cell (no fdem/biaxial), overlapping their neighbours by up to ~7 µm, with
// μ = 0 and γ_n = 0: the only force is the normal spring k_n δ, a conservative force
// with energy Σ_contacts ½ k_n δ². Each disc gets an impulse (fix addforce with an
// atom-style force for 2e-5 s), then the system evolves freely and its total energy
//     E = Σ_bodies ½ m v² + Σ_contacts ½ k_n δ²
// must stay constant up to the integrator's error. Velocity Verlet is second order: the
// energy error oscillates with an amplitude ∝ dt², so the largest deviation
// max_t |E(t) − E(0)| must drop by 4 when dt is halved. Contacts open and close during
// the run (the force is only C0 at δ = 0), which the scaling test includes.
// No torques act (central forces), so there is no rotational energy.
#include "run_helpers.h"
#include "test_packing.h"
#include "verification_util.h"

#include "core/packing_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

namespace {

using fdem::test::run_driver;
using fdem::test::work_dir;
using fdem::verify::column;

constexpr double kKn = 4e8;
constexpr double kSpacing = 0.01;
constexpr int kNx = 6, kNy = 6;
constexpr double kKickTime = 2e-5, kRunTime = 3e-4, kSampleTime = 1e-6;

std::string write_packing() {
  const std::string pk = work_dir("energy_packing");
  const double h = kSpacing * std::sqrt(3.0) / 2;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> jitter(-1e-6, 1e-6), grow(-4e-4, 6e-4);
  std::vector<fdem::test::PlacedDisc> discs;
  for (int j = 0; j < kNy; ++j)
    for (int i = 0; i < kNx; ++i) {
      const double x = (i + 0.5 * (j % 2) + 0.25) * kSpacing + jitter(rng);
      const double y = (j + 0.5) * h + jitter(rng);
      const double r = 0.5 * kSpacing * (1 + grow(rng));
      discs.push_back({x, y, r});
    }
  fdem::test::write_disc_packing(pk, kNx * kSpacing, kNy * h, discs);
  return pk;
}

const char* kScript = R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
compute pgl all pair/gran/local id delta
variable fx atom ${F}*sin(1.7*id+0.3)
variable fy atom ${F}*cos(2.3*id+1.1)
fix kick all addforce v_fx v_fy 0
run ${nkick}
unfix kick
dump c all local ${every} ${out}/contacts.dump c_pgl[1] c_pgl[2] c_pgl[4]
dump_modify c format "%.0f %.0f %.17g"
dump d all custom ${every} ${out}/discs.dump id vx vy omegaz
dump_modify d sort id format "%d %.17g %.17g %.17g"
run ${nrun}
)";

struct EnergyRun {
  double e0 = 0, max_dev = 0, ke_min = 0, ke_max = 0;
  int contacts_min = 0, contacts_max = 0, contact_changes = 0;
};

EnergyRun run_energy(const std::string& pk, double dt) {
  const std::string out = work_dir("energy_dt" + std::to_string(static_cast<int>(dt * 1e9)));
  std::filesystem::remove_all(out);
  fdem::test::write_text(out + ".in", kScript);
  auto vars = fdem::verify::run_vars(pk, out, {kKn, 0.75, 0.0, 0.0, dt});
  vars.insert(vars.end(), {{"F", "800"},
                           {"nkick", std::to_string(std::lround(kKickTime / dt))},
                           {"nrun", std::to_string(std::lround(kRunTime / dt))},
                           {"every", std::to_string(std::lround(kSampleTime / dt))}});
  EnergyRun e;
  const auto r = run_driver(out + ".in", vars, 1, out + ".log");
  fdem::verify::expect_ok(r);
  if (testing::Test::HasFatalFailure()) return e;
  const fdem::Packing p = fdem::read_packing(pk, {false});
  const auto discs = fdem::test::read_dump(out + "/discs.dump");
  const auto contacts = fdem::test::read_dump(out + "/contacts.dump");
  EXPECT_EQ(discs.size(), contacts.size());
  EXPECT_EQ(discs.size(), static_cast<std::size_t>(std::lround(kRunTime / kSampleTime)) + 1);
  e.ke_min = 1e300;
  e.contacts_min = 1 << 30;
  int last_contacts = -1;
  for (std::size_t k = 0; k < std::min(discs.size(), contacts.size()); ++k) {
    const int iv = column(discs[k], "vx"), iw = column(discs[k], "omegaz");
    const int id = column(discs[k], "id");
    double ke = 0, pe = 0;
    for (const auto& row : discs[k].rows) {
      const double m = p.grains.at(static_cast<std::size_t>(row[id]) - 1).mass;
      ke += 0.5 * m * (row[iv] * row[iv] + row[iv + 1] * row[iv + 1]);
      EXPECT_LT(std::fabs(row[iw]), 1e-9) << "frictionless discs must not spin";
    }
    int n = 0;
    for (const auto& row : contacts[k].rows)
      if (row[2] > 0) {
        pe += 0.5 * kKn * row[2] * row[2];
        ++n;
      }
    const double E = ke + pe;
    if (k == 0) e.e0 = E;
    e.max_dev = std::max(e.max_dev, std::fabs(E - e.e0));
    e.ke_min = std::min(e.ke_min, ke / E);
    e.ke_max = std::max(e.ke_max, ke / E);
    e.contacts_min = std::min(e.contacts_min, n);
    e.contacts_max = std::max(e.contacts_max, n);
    if (last_contacts >= 0 && n != last_contacts) ++e.contact_changes;
    last_contacts = n;
  }
  return e;
}

// dt = 1e-6 … 1.25e-7 s (four halvings): ω dt = 0.07 … 0.009 for the stiffest disc (six
// contacts, ω = √(6 k_n/m) ≈ 7e4 rad/s; the critical step of the packing is 1.3e-5 s).
// The run is short (3e-4 s, about six contact periods) because the packing is chaotic:
// the runs' trajectories, which start O(dt²) apart, must stay alike for their errors to
// be comparable. Asserted: the order p fitted to log(error) against log(dt) over the
// four steps is 2 ± 0.2, and each ratio of successive errors is 4 ± 1 (the maximum of an
// oscillating error over a finite sample is a noisy estimator of its amplitude, and the
// contact openings, where the force is only C0, add a small non-smooth part). A
// first-order error would give p = 1 and ratios of 2; an error not from the integrator
// (a missing term in E, energy pumped in by the contact model) no decrease at all.
TEST(EnergyConservation, ErrorScalesWithTheSquareOfTheTimeStep) {
  const std::string pk = write_packing();
  const double dts[4] = {1e-6, 5e-7, 2.5e-7, 1.25e-7};
  EnergyRun runs[4];
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int k = 0; k < 4; ++k) {
    runs[k] = run_energy(pk, dts[k]);
    if (HasFatalFailure()) return;
    const double rel = runs[k].max_dev / runs[k].e0;
    std::printf("[energy] dt %g s: E0 = %.6g J, max |E - E0|/E0 = %.3e, kinetic share %.2f..%.2f, "
                "contacts %d..%d (%d changes)\n", dts[k], runs[k].e0, rel, runs[k].ke_min,
                runs[k].ke_max, runs[k].contacts_min, runs[k].contacts_max,
                runs[k].contact_changes);
    const double x = std::log(dts[k]), y = std::log(rel);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  // The test is meaningful: energy moves between kinetic and elastic, contacts change.
  EXPECT_GT(runs[3].ke_max - runs[3].ke_min, 0.1);
  EXPECT_GT(runs[3].contact_changes, 10);
  // Conserved to 1e-3 even at the largest step (measured 2e-4).
  EXPECT_LT(runs[0].max_dev / runs[0].e0, 1e-3);
  for (int k = 0; k < 3; ++k) {
    const double ratio = runs[k].max_dev / runs[k + 1].max_dev;
    EXPECT_GT(ratio, 3.0) << "dt " << dts[k] << " -> " << dts[k + 1];
    EXPECT_LT(ratio, 5.0) << "dt " << dts[k] << " -> " << dts[k + 1];
    std::printf("[energy] error ratio dt %g / dt %g = %.3f (dt^2: 4)\n", dts[k], dts[k + 1], ratio);
  }
  const double order = (4 * sxy - sx * sy) / (4 * sxx - sx * sx);
  EXPECT_NEAR(order, 2.0, 0.2);
  std::printf("[energy] fitted order of the energy error: %.3f\n", order);
}

}  // namespace
