// ParaView for any run (docs/fix_fdem_vtk.md): in.biaxial with -var vtk_every N writes
// OUT/paraview/grains.pvd and contacts.pvd during the shear. For a short shear of a small
// generated packing, with fix fdem/rigid2d and with plain spheres (discs), on 1 rank
// (in.biaxial) and on 2 (in.biaxial_resume from its consolidated.restart):
//   - both collections parse (VTK's XML parser) and list one file per frame, at strictly
//     increasing times that are shear.csv's eps_a at the frame's step;
//   - every .vtp reads with VTK's vtkXMLPolyDataReader, with one polygon per grain and one
//     line per contact (shear.csv's n_contacts at that step);
//   - the force network of the file gives the stress of shear.csv at that step:
//     σ = Σ f ⊗ l / (A t) over the lines, l = a line's end minus its start;
//   - the series is output only: a shear with vtk_every 0 writes the same shear.csv, byte
//     for byte.
#include "integrator_runs.h"
#include "run_helpers.h"

#include "postproc/paraview/paraview_series.h"
#include "postproc/paraview/vtp_file.h"

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

namespace {

using namespace fdem::test;

constexpr int kGrains = 60;
constexpr int kOutputEvery = 50;
constexpr int kVtkEvery = 100;  // a multiple of output_every: every frame has its CSV row

// A short shear; the consolidation shortened by a faster servo (as in test_restart_files).
std::vector<std::pair<std::string, std::string>> shear_vars(const std::string& out,
                                                            const std::string& integrator,
                                                            int vtk_every) {
  return {{"out", out}, {"integrator", integrator}, {"target_strain", "0.004"},
          {"strain_rate", "1.0"}, {"output_every", std::to_string(kOutputEvery)},
          {"restart_every", "1000000"}, {"thermo_every", "100000"}, {"servo_gain", "8"},
          {"servo_max_rate", "4"}, {"vtk_every", std::to_string(vtk_every)}};
}

std::string tail_of(const std::string& s) { return s.substr(s.size() > 3000 ? s.size() - 3000 : 0); }

// shear.csv's data rows (comment lines above the header skipped).
std::string csv_data(const std::string& path) {
  const std::string s = slurp(path);
  const auto header = s.find("step,");
  return header == std::string::npos ? std::string() : s.substr(header);
}

// Checks the series of the run in `out` against its shear.csv; returns the number of
// lines of its first frame.
long expect_series_is_the_runs_state(const std::string& out, const std::string& what) {
  SCOPED_TRACE(what);
  const fdem::CsvTable shear = read_output_csv(out + "/shear.csv");
  std::map<long, std::size_t> row_of_step;
  for (std::size_t k = 0; k < shear.rows.size(); ++k)
    row_of_step[static_cast<long>(shear.at(k, "step"))] = k;
  const std::string dir = out + "/paraview";
  const auto grains = fdem::read_pvd_collection(dir + "/grains.pvd");
  const auto contacts = fdem::read_pvd_collection(dir + "/contacts.pvd");
  EXPECT_GE(grains.size(), 4u);
  EXPECT_EQ(grains.size(), contacts.size());
  const std::regex name(R"(grains\.(\d+)\.vtp)");
  long first_lines = -1;
  double worst = 0.0;  // largest |σ_file − σ_csv| / p
  for (std::size_t k = 0; k < grains.size() && k < contacts.size(); ++k) {
    const auto& [t, file] = grains[k];
    std::smatch m;
    EXPECT_TRUE(std::regex_match(file, m, name)) << file;
    if (m.empty()) continue;
    const long step = std::stol(m[1]);
    EXPECT_EQ(contacts[k].first, t);
    EXPECT_EQ(contacts[k].second, "contacts." + std::to_string(step) + ".vtp");
    if (k > 0) EXPECT_GT(t, grains[k - 1].first) << file << ": the times do not increase";
    // A frame on a step of output_every, or the shear's last step (both write then).
    EXPECT_TRUE(step % kVtkEvery == 0 || k + 1 == grains.size()) << file;
    if (!row_of_step.count(step)) {
      ADD_FAILURE() << "shear.csv has no row of step " << step;
      continue;
    }
    const std::size_t row = row_of_step[step];
    // shear.csv prints 10 significant digits: |Δ| ≤ 5e-10 |eps_a|.
    const double eps_a = shear.at(row, "eps_a");
    EXPECT_NEAR(t, eps_a, 5e-10 * std::fabs(eps_a)) << file;

    const auto g = fdem::read_polydata(dir + "/" + file);
    EXPECT_EQ(g->GetNumberOfPolys(), kGrains) << file;
    EXPECT_EQ(g->GetFieldData()->GetArray("TimeValue")->GetTuple1(0), t) << file;
    for (const char* a : {"grain_id", "rotation", "velocity", "angular_velocity"})
      EXPECT_NE(g->GetCellData()->GetArray(a), nullptr) << file << " has no " << a;

    const auto c = fdem::read_polydata(dir + "/" + contacts[k].second);
    const long lines = c->GetNumberOfLines();
    if (k == 0) first_lines = lines;
    EXPECT_EQ(lines, static_cast<long>(shear.at(row, "n_contacts"))) << contacts[k].second;
    vtkDataArray* force = c->GetCellData()->GetArray("force");
    if (!force) {
      ADD_FAILURE() << contacts[k].second << " has no force";
      continue;
    }
    for (const char* a : {"f_n", "abs_f_n", "f_t", "normal", "grain_p", "grain_q"})
      EXPECT_NE(c->GetCellData()->GetArray(a), nullptr) << contacts[k].second << " has no " << a;
    // The Love–Weber stress of the file's lines, as compute fdem/stress defines it.
    Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
    vtkNew<vtkIdList> ids;
    for (vtkIdType j = 0; j < lines; ++j) {
      c->GetLines()->GetCellAtId(j, ids);
      double a[3], b[3];  // GetPoint(id) returns one buffer of VTK's: copy each point
      c->GetPoint(ids->GetId(0), a);
      c->GetPoint(ids->GetId(ids->GetNumberOfIds() - 1), b);
      const double* f = force->GetTuple3(j);
      sum += Eigen::Vector2d(f[0], f[1]) * Eigen::Vector2d(b[0] - a[0], b[1] - a[1]).transpose();
    }
    vtkFieldData* fd = c->GetFieldData();
    const double area = fd->GetArray("cell_size")->GetComponent(0, 0) *
                        fd->GetArray("cell_size")->GetComponent(0, 1);
    const Eigen::Matrix2d sigma = sum / (area * fd->GetArray("thickness")->GetTuple1(0));
    // Tolerance: shear.csv prints 10 significant digits (|Δ| ≤ 5e-10 |σ_ij|); the file holds
    // the same contacts' doubles (binary), summed in another order and with the branch
    // vector recovered as (c_p + l) − c_p: each changes σ by at most a few hundred ulps of
    // Σ|f||l|/(A t) ≈ 2p (a 60-grain cell, |c_p| ≤ 0.1 m), below 1e-13 p; 1e-12 p covers it.
    const double p = shear.at(row, "p");
    const auto near = [&](double v, double csv, const char* comp) {
      EXPECT_NEAR(v, csv, 5e-10 * std::fabs(csv) + 1e-12 * p) << comp << " at step " << step;
      worst = std::max(worst, std::fabs(v - csv) / p);
    };
    near(sigma(0, 0), shear.at(row, "sxx"), "sxx");
    near(sigma(1, 1), shear.at(row, "syy"), "syy");
    near(0.5 * (sigma(0, 1) + sigma(1, 0)), shear.at(row, "sxy"), "sxy");
  }
  // Written atomically: no temporary file is left in the folder.
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  std::printf("[%s] %zu frames, eps_a %.6g to %.6g, %ld contacts in the first; stress of the "
              "lines against shear.csv: worst |diff|/p %.2g\n", what.c_str(), grains.size(),
              grains.empty() ? 0.0 : grains.front().first,
              grains.empty() ? 0.0 : grains.back().first, first_lines, worst);
  return first_lines;
}

// in.biaxial with the series on 1 rank; from its consolidated.restart the same shear
// without the series (the same shear.csv), and with it on 2 ranks.
void expect_series_of_any_run(const std::string& integrator, const std::string& d3) {
  const std::string name = "vtk_" + integrator;
  const std::string packing = generated_packing(name, kGrains, d3);
  const std::string out = work_dir(name);
  std::filesystem::remove_all(out);
  auto vars = shear_vars(out, integrator, kVtkEvery);
  vars.push_back({"packing", packing});
  const auto run = run_driver("input_scripts/in.biaxial", vars, 1, out + ".log", 300);
  ASSERT_EQ(run.exit_code, 0) << tail_of(run.output);
  ASSERT_NE(run.output.find("fdem/integrator: " + integrator), std::string::npos);
  const long lines_np1 = expect_series_is_the_runs_state(out, integrator + ", 1 rank");

  const auto resume = [&](const std::string& dir, int nprocs, int vtk_every, const std::string& pk) {
    std::filesystem::remove_all(dir);
    auto v = shear_vars(dir, integrator, vtk_every);
    v.push_back({"resume", out + "/consolidated.restart"});
    v.push_back({"packing", pk});
    return run_driver("input_scripts/in.biaxial_resume", v, nprocs, dir + ".log", 300);
  };
  const std::string plain = out + "_without_series";
  const auto without = resume(plain, 1, 0, "none");
  ASSERT_EQ(without.exit_code, 0) << tail_of(without.output);
  EXPECT_FALSE(std::filesystem::exists(plain + "/paraview"));
  const std::string rows = csv_data(plain + "/shear.csv");
  EXPECT_GT(std::count(rows.begin(), rows.end(), '\n'), 10);
  EXPECT_EQ(csv_data(out + "/shear.csv"), rows) << "the series changed the shear";

  const std::string two = out + "_np2";
  const auto np2 = resume(two, 2, kVtkEvery, packing);
  ASSERT_EQ(np2.exit_code, 0) << tail_of(np2.output);
  const long lines_np2 = expect_series_is_the_runs_state(two, integrator + ", 2 ranks, resumed");
  // The first frame is the consolidated sample on either number of ranks.
  EXPECT_EQ(lines_np1, lines_np2);
}

}  // namespace

TEST(PluginVtk, Rigid2dSeriesIsTheShearsStateOnOneAndTwoRanks) {
  expect_series_of_any_run("rigid2d", "0.12");
}

TEST(PluginVtk, DiscSeriesIsTheShearsStateOnOneAndTwoRanks) {
  expect_series_of_any_run("discs", "0");
}

// The contours are the packing folder's, which a restart file does not hold: a resumed
// run with the series and without -var packing is refused before its first step, naming
// what to give; so is a folder of another packing.
TEST(PluginVtk, ASeriesWithoutThePackingFolderIsRefused) {
  const std::string out = work_dir("vtk_rigid2d");
  if (!std::filesystem::exists(out + "/consolidated.restart"))
    GTEST_SKIP() << "needs PluginVtk.Rigid2dSeriesIsTheShearsStateOnOneAndTwoRanks";
  const std::string dir = out + "_refused";
  std::filesystem::remove_all(dir);
  auto vars = shear_vars(dir, "rigid2d", kVtkEvery);
  vars.push_back({"resume", out + "/consolidated.restart"});
  auto no_packing = vars;
  no_packing.push_back({"packing", "none"});
  const auto r = run_driver("input_scripts/in.biaxial_resume", no_packing, 1, dir + ".log", 120);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("fix fdem/vtk: packing none: the series draws the grains' contours"),
            std::string::npos) << tail_of(r.output);
  EXPECT_FALSE(std::filesystem::exists(dir + "/paraview"));

  const std::string other = generated_packing("vtk_other", 30, "0.12");
  auto wrong = vars;
  wrong.push_back({"packing", other});
  const auto w = run_driver("input_scripts/in.biaxial_resume", wrong, 1, dir + "_other.log", 120);
  EXPECT_NE(w.exit_code, 0);
  EXPECT_NE(w.output.find("fix fdem/vtk: packing " + other + " has 30 grains, the run 60 bodies"),
            std::string::npos) << tail_of(w.output);
}
