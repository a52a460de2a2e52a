// Stress of static periodic lattices (docs/verification.md, "Love–Weber stress of static
// lattices"): compute fdem/stress and compute fdem/stress/virial against the analytic
// Love–Weber stress σ_ij = (1/(A t)) Σ_c f_i l_j of a lattice of overlapping discs,
// where every contact carries f = k_n δ along its branch vector l (|l| the lattice
// spacing) and the state is static (all forces balance by symmetry).
//   - square lattice, spacing a, overlap δ = 2R − a: σxx = σyy = k_n δ / (a t), σxy = 0
//   - rectangular lattice a_x × a_y, overlaps δ_x = 2R − a_x, δ_y = 2R − a_y:
//       σxx = k_n δ_x / (a_y t), σyy = k_n δ_y / (a_x t), σxy = 0
//   - hexagonal lattice, spacing a: three contacts per disc on directions 0°, 60°, 120°
//     (Σ n⊗n = 3/2 I), cell area √3/2 a² per disc: σxx = σyy = √3 k_n δ / (a t), σxy = 0
// Compression positive. The rectangular case uses t = 0.5 m (the stress is per unit
// thickness) and also runs on 2 ranks, its contacts then crossing the sub-domain
// boundary.
#include "run_helpers.h"
#include "test_packing.h"
#include "verification_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace {

using fdem::test::PlacedDisc;
using fdem::test::run_driver;
using fdem::test::work_dir;

constexpr double kKn = 4e8;

const char* kScript = R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
compute s all fdem/stress thickness ${thickness}
compute sv all fdem/stress/virial thickness ${thickness}
variable sxx equal c_s[1]
variable syy equal c_s[2]
variable sxy equal c_s[3]
variable nc equal c_s[10]
variable vxx equal c_sv[1]
variable vyy equal c_sv[2]
thermo_style custom step c_s[1] c_s[2] c_s[3] c_sv[1] c_sv[2]
thermo 100
run 0
print "STRESS0 ${sxx} ${syy} ${sxy} ${vxx} ${vyy} ${nc}"
run 100
print "STRESS1 ${sxx} ${syy} ${sxy} ${vxx} ${vyy} ${nc}"
)";

struct Lattice {
  std::string name;
  double lx, ly, thickness;
  std::vector<PlacedDisc> discs;
  double sxx, syy;  // analytic
  int contacts;
};

// Tolerance 1e-9 relative: the overlaps (1e-5 m) come from positions ~0.04 m with
// round-off ~1e-17 m, i.e. 1e-12 relative, and the lattice does not move (forces balance
// to round-off). σxy below 1e-9 of the normal stresses.
void check(const Lattice& L, int nprocs) {
  const std::string pk = work_dir("lattice_" + L.name + "_packing");
  fdem::test::write_disc_packing(pk, L.lx, L.ly, L.discs, L.thickness);
  const std::string out = work_dir("lattice_" + L.name + "_np" + std::to_string(nprocs));
  std::filesystem::remove_all(out);
  fdem::test::write_text(out + ".in", kScript);
  auto vars = fdem::verify::run_vars(pk, out, {kKn, 0.75, 1e4, 0.5, 1e-7});
  vars.push_back({"thickness", std::to_string(L.thickness)});
  const auto r = run_driver(out + ".in", vars, nprocs, out + ".log");
  ASSERT_NO_FATAL_FAILURE(fdem::verify::expect_ok(r));
  for (const char* tag : {"STRESS0", "STRESS1"}) {
    const auto v = fdem::verify::tagged(r.output, tag);
    ASSERT_EQ(v.size(), 6u);
    const double scale = std::max(L.sxx, L.syy);
    EXPECT_NEAR(v[0], L.sxx, 1e-9 * L.sxx) << L.name << " fdem/stress sxx " << tag;
    EXPECT_NEAR(v[1], L.syy, 1e-9 * L.syy) << L.name << " fdem/stress syy " << tag;
    EXPECT_NEAR(v[2], 0.0, 1e-9 * scale) << L.name << " fdem/stress sxy " << tag;
    EXPECT_NEAR(v[3], L.sxx, 1e-9 * L.sxx) << L.name << " fdem/stress/virial sxx " << tag;
    EXPECT_NEAR(v[4], L.syy, 1e-9 * L.syy) << L.name << " fdem/stress/virial syy " << tag;
    EXPECT_EQ(v[5], L.contacts) << L.name << " contacts " << tag;
    const double worst = std::max({std::fabs(v[0] / L.sxx - 1), std::fabs(v[1] / L.syy - 1),
                                   std::fabs(v[3] / L.sxx - 1), std::fabs(v[4] / L.syy - 1)});
    std::printf("[love-weber] %s on %d rank(s), %s: sxx %.12g syy %.12g sxy %.3g "
                "(virial sxx %.12g syy %.12g) Pa; analytic sxx %.12g syy %.12g; largest "
                "relative difference %.1e\n", L.name.c_str(), nprocs, tag, v[0], v[1], v[2],
                v[3], v[4], L.sxx, L.syy, worst);
  }
}

Lattice rectangular(int nx, int ny, double ax, double ay, double r, double t,
                    const std::string& name) {
  Lattice L{name, nx * ax, ny * ay, t, {}, 0, 0, 2 * nx * ny};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) L.discs.push_back({(i + 0.5) * ax, (j + 0.5) * ay, r});
  L.sxx = kKn * (2 * r - ax) / (ay * t);
  L.syy = kKn * (2 * r - ay) / (ax * t);
  return L;
}

TEST(LoveWeberStatic, SquareLattice) {
  const double a = 0.01, delta = 1e-5;
  const Lattice L = rectangular(4, 4, a, a, 0.5 * (a + delta), 1.0, "square");
  EXPECT_NEAR(L.sxx, kKn * delta / (a * 1.0), 1e-10 * L.sxx);  // σ = k_n δ / (a t) = 4e5 Pa
  check(L, 1);
}

TEST(LoveWeberStatic, RectangularLatticeIsAnisotropic) {
  // R = 5.01 mm: δ_x = 20 µm, δ_y = 15 µm; σxx = 1.5992e6 Pa, σyy = 1.2e6 Pa at t = 0.5 m.
  const Lattice L = rectangular(4, 3, 0.01, 0.010005, 5.01e-3, 0.5, "rectangular");
  check(L, 1);
  check(L, 2);
}

TEST(LoveWeberStatic, HexagonalLattice) {
  const double a = 0.01, delta = 1e-5, r = 0.5 * (a + delta), h = a * std::sqrt(3.0) / 2;
  const int nx = 4, ny = 4;  // even number of rows: the lattice is periodic in y
  Lattice L{"hexagonal", nx * a, ny * h, 1.0, {}, 0, 0, 3 * nx * ny};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      L.discs.push_back({(i + 0.25 + 0.5 * (j % 2)) * a, (j + 0.5) * h, r});
  L.sxx = L.syy = std::sqrt(3.0) * kKn * delta / (a * 1.0);
  check(L, 1);
}

}  // namespace
