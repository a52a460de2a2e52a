#include "integrator_runs.h"

#include "run_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

namespace fdem::test {

std::string generated_packing(const std::string& name, int n, const std::string& d3) {
  const std::string dir = work_dir("integrator_packings") + "/" + name;
  std::filesystem::remove_all(dir);
  const std::string cmd = std::string(FDEM_FOURIER_GEN) + " pack --n " + std::to_string(n) +
                          " --d3 " + d3 + " --seed 4 --radius-min 0.004 --radius-max 0.008 --out " +
                          dir + " > " + dir + ".log 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return dir;
}

namespace {

// in.biaxial with a dump of the out-of-plane degrees of freedom during the shear.
const char* kScript = R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
fdem/check_settings
include ${scripts}/in.fdem_setup
include ${scripts}/in.fdem_consolidate
dump planar all custom ${output_every} ${out}/planar.dump id z vz omegax omegay
dump_modify planar format "%d %.17g %.17g %.17g %.17g"
include ${scripts}/in.fdem_shear
)";

std::string tail(const std::string& s) { return s.substr(s.size() > 4000 ? s.size() - 4000 : 0); }

}  // namespace

const IntegratorRun& integrator_run(const std::string& packing, int n, const std::string& d3,
                                    const std::string& integrator, int nprocs) {
  static std::map<std::string, std::string> packings;
  static std::map<std::string, IntegratorRun> runs;
  if (!packings.count(packing)) packings[packing] = generated_packing(packing, n, d3);
  const std::string name = packing + "_" + integrator + "_np" + std::to_string(nprocs);
  if (runs.count(name)) return runs[name];
  IntegratorRun& r = runs[name];
  r.out = work_dir("run_" + name);
  std::filesystem::remove_all(r.out);
  const std::string script = r.out + ".in";
  write_text(script, kScript);
  const auto res = run_driver(script,
                              {{"packing", packings[packing]}, {"out", r.out},
                               {"integrator", integrator},
                               {"target_strain", kIntegratorRunShearStrain},
                               {"output_every", std::to_string(kIntegratorRunOutputEvery)},
                               {"thermo_every", "5000"}, {"restart_every", "1000"}},
                              nprocs, r.out + ".log");
  EXPECT_EQ(res.exit_code, 0) << tail(res.output);
  EXPECT_EQ(res.output.find("ERROR"), std::string::npos) << res.output;
  EXPECT_NE(res.output.find("fdem/integrator: " + integrator), std::string::npos);
  r.consolidation = read_output_csv(r.out + "/consolidation.csv");
  r.shear = read_output_csv(r.out + "/shear.csv");
  return r;
}

void expect_same_start(const IntegratorRun& a, const IntegratorRun& b) {
  EXPECT_EQ(a.consolidation.header, b.consolidation.header);
  EXPECT_EQ(a.shear.header, b.shear.header);
  ASSERT_GT(a.shear.rows.size(), 10u);
  ASSERT_EQ(a.consolidation.at(0, "step"), 0.0);
  EXPECT_EQ(a.consolidation.at(0, "n_contacts"), b.consolidation.at(0, "n_contacts"));
  EXPECT_NEAR(a.consolidation.at(0, "p"), b.consolidation.at(0, "p"),
              1e-9 * std::fabs(b.consolidation.at(0, "p")) + 1e-9);
}

double consolidated_solid_fraction(const IntegratorRun& r) {
  return 1.0 / (1.0 - r.consolidation.rows.back()[r.consolidation.column("eps_v")]);
}

CurveDifference compare_shear(const CsvTable& a, const CsvTable& b) {
  EXPECT_EQ(a.rows.size(), b.rows.size());
  CurveDifference d;
  const std::size_t n = std::min(a.rows.size(), b.rows.size());
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_NEAR(a.at(k, "eps_a"), b.at(k, "eps_a"), 1e-9) << "row " << k;
    const double dq = std::fabs(a.at(k, "q_over_p") - b.at(k, "q_over_p"));
    d.max = std::max(d.max, dq);
    d.mean += dq / n;
  }
  return d;
}

void expect_planar(const IntegratorRun& r, std::size_t n_spheres) {
  const auto snaps = read_dump(r.out + "/planar.dump");
  ASSERT_GT(snaps.size(), 5u);
  for (const auto& snap : snaps) {
    ASSERT_EQ(snap.rows.size(), n_spheres);
    for (const auto& row : snap.rows)
      for (int c = 1; c <= 4; ++c)
        ASSERT_EQ(row[c], 0.0) << snap.columns[c] << " of atom " << row[0] << " at step "
                               << snap.step;
  }
}

double resumed_difference(const IntegratorRun& full, long exact_steps,
                          const std::string& expected_integrator) {
  const CsvTable& f = full.shear;
  long restart_step = -1;
  for (std::size_t k = 1; k + 3 < f.rows.size() && restart_step < 0; ++k) {
    const long st = static_cast<long>(f.at(k, "step"));
    if (std::filesystem::exists(full.out + "/shear." + std::to_string(st) + ".restart"))
      restart_step = st;
  }
  EXPECT_GT(restart_step, 0) << "no shear restart file in " << full.out;
  if (restart_step < 0) return INFINITY;
  const std::string out = full.out + "_resumed";
  std::filesystem::remove_all(out);
  const auto r = run_driver("input_scripts/in.biaxial_resume",
                            {{"resume", full.out + "/shear." + std::to_string(restart_step) + ".restart"},
                             {"out", out}, {"target_strain", kIntegratorRunShearStrain},
                             {"output_every", std::to_string(kIntegratorRunOutputEvery)},
                             {"thermo_every", "5000"}, {"restart_every", "1000"}},
                            1, out + ".log");
  EXPECT_EQ(r.exit_code, 0) << tail(r.output);
  EXPECT_NE(r.output.find("fdem/integrator: " + expected_integrator), std::string::npos);
  const CsvTable part = read_output_csv(out + "/shear.csv");
  EXPECT_GT(part.rows.size(), 2u);
  std::map<long, std::size_t> row_of_step;
  for (std::size_t k = 0; k < f.rows.size(); ++k) row_of_step[static_cast<long>(f.at(k, "step"))] = k;
  double worst = 0.0;
  for (std::size_t k = 0; k < part.rows.size(); ++k) {
    const long st = static_cast<long>(part.at(k, "step"));
    EXPECT_TRUE(row_of_step.count(st)) << "step " << st << " not in the full run";
    if (!row_of_step.count(st) || st > restart_step + exact_steps) break;
    for (std::size_t c = 0; c < f.header.size(); ++c) {
      const double ref = f.rows[row_of_step[st]][c], v = part.rows[k][part.column(f.header[c])];
      if (ref == v || (std::isnan(ref) && std::isnan(v))) continue;
      worst = std::max(worst, std::isfinite(ref - v) ? std::fabs(v - ref) / std::max(std::fabs(ref), 1e-3)
                                                     : INFINITY);
    }
  }
  EXPECT_EQ(part.rows.back()[part.column("step")], f.rows.back()[f.column("step")]);
  return worst;
}

}  // namespace fdem::test
