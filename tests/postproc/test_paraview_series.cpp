// The ParaView series' PolyData on hand-built frames (postproc/paraview/paraview_series.h):
// the grains' contours at their poses with their per-grain data, the contact lines with
// their forces, the files as VTK's own reader reads them back, and the .pvd collections.
#include "postproc/paraview/paraview_series.h"
#include "postproc/paraview/vtp_file.h"

#include "core/love_weber_stress.h"
#include "temp_dir.h"  // tests/core

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace fdem;
namespace fs = std::filesystem;

namespace {

// Two unit squares: grain 0 centred at (1, 1) with orientation 0.3, grain 1 at (3, 1)
// with orientation 0, in a 4 × 2 cell.
Packing two_squares() {
  Packing p;
  p.Lx = 4;
  p.Ly = 2;
  p.thickness = 0.5;
  for (int i = 0; i < 2; ++i) {
    PackingGrain g;
    g.id = i;
    g.x = 1 + 2 * i;
    g.y = 1;
    g.theta = i == 0 ? 0.3 : 0.0;
    p.grains.push_back(g);
    const double x = g.x;
    p.contours.push_back({{x - 0.5, 0.5}, {x + 0.5, 0.5}, {x + 0.5, 1.5}, {x - 0.5, 1.5}});
  }
  return p;
}

// The two grains moved and turned, and two contacts: one inside the cell, one across its
// periodic x boundary (branch −1.5 from body 2 to body 1's image).
SeriesFrame frame() {
  SeriesFrame f;
  f.step = 1200;
  f.time = 0.1 + 0.2;  // not a short decimal: the collection must keep every digit
  f.cell_origin = {0.0, 0.0};
  f.cell_size = {4.0, 2.0};
  f.thickness = 0.5;
  f.grains.push_back({1, {1.25, 1.0}, 0.3 + M_PI / 2, 1.5, {0.1, -0.2}, 3.0});
  f.grains.push_back({2, {3.75, 1.0}, 0.0, -0.25, {0.0, 0.5}, -1.0});
  Contact c;
  c.body_p = 1;
  c.body_q = 2;
  c.normal = {1.0, 0.0};
  c.force = {3.0, 2.0};  // f_n = 3 (compression), f_t = 2 along t = (0, 1)
  c.branch = {2.5, 0.0};
  c.contact_point = {1.25, 0.1};
  f.contacts.push_back(c);
  Contact across;
  across.body_p = 2;
  across.body_q = 1;
  across.normal = {0.6, 0.8};
  across.force = {-0.6, -0.8};  // pulling: f_n = −1, f_t = 0
  across.branch = {1.5, 0.0};   // q's image at x = 5.25, outside the cell
  across.contact_point = {0.75, 0.0};
  f.contacts.push_back(across);
  return f;
}

vtkIdType points_of_cell(vtkCellArray* cells, vtkIdType k, vtkIdList* ids) {
  cells->GetCellAtId(k, ids);
  return ids->GetNumberOfIds();
}

}  // namespace

TEST(ParaviewSeries, ContourTurnsByTheChangeOfAngleAboutTheNewCentre) {
  const Packing p = two_squares();
  // Body 1 = grain 0: a quarter turn from its packing orientation, moved to (3, 2):
  // (0.5, 0.5) is (−0.5, −0.5) from the centroid and turns to (0.5, −0.5).
  const Polygon c = placed_contour(p, 1, {3.0, 2.0}, 0.3 + M_PI / 2);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_NEAR(c[0].x(), 3.5, 1e-12);
  EXPECT_NEAR(c[0].y(), 1.5, 1e-12);
  EXPECT_NEAR(c[2].x(), 2.5, 1e-12);
  EXPECT_NEAR(c[2].y(), 2.5, 1e-12);
  EXPECT_THROW(placed_contour(p, 3, {0, 0}, 0), std::runtime_error);  // no grain 2
  EXPECT_THROW(placed_contour(p, 0, {0, 0}, 0), std::runtime_error);
  Packing no_contours = p;
  no_contours.contours.clear();
  try {
    placed_contour(no_contours, 1, {0, 0}, 0);
    ADD_FAILURE() << "a packing without contours was drawn";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("contours.csv"), std::string::npos) << e.what();
  }
}

TEST(ParaviewSeries, OnePolygonPerGrainWithItsData) {
  const Packing p = two_squares();
  const SeriesFrame f = frame();
  const auto pd = grain_polydata(p, f);
  ASSERT_EQ(pd->GetNumberOfPolys(), 2);
  ASSERT_EQ(pd->GetNumberOfPoints(), 8);
  ASSERT_EQ(pd->GetNumberOfLines(), 0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType k = 0; k < 2; ++k) {
    ASSERT_EQ(points_of_cell(pd->GetPolys(), k, ids), 4);
    const Polygon c = placed_contour(p, f.grains[k].id, f.grains[k].centre, f.grains[k].angle);
    for (vtkIdType j = 0; j < 4; ++j) {
      const double* x = pd->GetPoint(ids->GetId(j));
      EXPECT_EQ(x[0], c[j].x());
      EXPECT_EQ(x[1], c[j].y());
      EXPECT_EQ(x[2], 0.0);
    }
  }
  vtkCellData* cd = pd->GetCellData();
  ASSERT_NE(cd->GetArray("grain_id"), nullptr);
  EXPECT_EQ(cd->GetArray("grain_id")->GetTuple1(1), 1.0);  // body 2 = grain 1
  EXPECT_EQ(cd->GetArray("rotation")->GetTuple1(0), 1.5);
  ASSERT_EQ(cd->GetArray("velocity")->GetNumberOfComponents(), 3);
  EXPECT_EQ(cd->GetArray("velocity")->GetComponent(0, 1), -0.2);
  EXPECT_EQ(cd->GetArray("angular_velocity")->GetTuple1(1), -1.0);
  vtkFieldData* fd = pd->GetFieldData();
  EXPECT_EQ(fd->GetArray("TimeValue")->GetTuple1(0), 0.1 + 0.2);
  EXPECT_EQ(fd->GetArray("step")->GetTuple1(0), 1200.0);
  EXPECT_EQ(fd->GetArray("cell_size")->GetComponent(0, 0), 4.0);
  EXPECT_EQ(fd->GetArray("thickness")->GetTuple1(0), 0.5);

  SeriesFrame without = f;
  without.has_velocities = false;
  EXPECT_EQ(grain_polydata(p, without)->GetCellData()->GetArray("velocity"), nullptr);
  SeriesFrame unknown = f;
  unknown.grains[1].id = 7;
  EXPECT_THROW(grain_polydata(p, unknown), std::runtime_error);
}

TEST(ParaviewSeries, OneLinePerContactFromCentreThroughContactPointToTheBranchEnd) {
  const SeriesFrame f = frame();
  const auto pd = contact_polydata(f);
  ASSERT_EQ(pd->GetNumberOfLines(), 2);
  ASSERT_EQ(pd->GetNumberOfPolys(), 0);
  vtkNew<vtkIdList> ids;
  const double expected[2][3][2] = {{{1.25, 1.0}, {2.5, 1.1}, {3.75, 1.0}},
                                    {{3.75, 1.0}, {4.5, 1.0}, {5.25, 1.0}}};  // leaves the cell
  for (vtkIdType k = 0; k < 2; ++k) {
    ASSERT_EQ(points_of_cell(pd->GetLines(), k, ids), 3);
    for (vtkIdType j = 0; j < 3; ++j) {
      EXPECT_DOUBLE_EQ(pd->GetPoint(ids->GetId(j))[0], expected[k][j][0]) << k << " " << j;
      EXPECT_DOUBLE_EQ(pd->GetPoint(ids->GetId(j))[1], expected[k][j][1]) << k << " " << j;
    }
  }
  vtkCellData* cd = pd->GetCellData();
  EXPECT_EQ(cd->GetArray("f_n")->GetTuple1(0), 3.0);
  EXPECT_EQ(cd->GetArray("f_t")->GetTuple1(0), 2.0);
  EXPECT_NEAR(cd->GetArray("f_n")->GetTuple1(1), -1.0, 1e-15);
  EXPECT_NEAR(cd->GetArray("abs_f_n")->GetTuple1(1), 1.0, 1e-15);
  EXPECT_NEAR(cd->GetArray("f_t")->GetTuple1(1), 0.0, 1e-15);
  EXPECT_EQ(cd->GetArray("force")->GetComponent(1, 1), -0.8);
  EXPECT_EQ(cd->GetArray("normal")->GetComponent(1, 0), 0.6);
  EXPECT_EQ(cd->GetArray("grain_p")->GetTuple1(1), 1.0);
  EXPECT_EQ(cd->GetArray("grain_q")->GetTuple1(1), 0.0);
  // Point data for ParaView's Tube filter: each line's three points carry its |f_n|.
  ASSERT_NE(pd->GetPointData()->GetArray("abs_f_n"), nullptr);
  for (vtkIdType j = 0; j < 3; ++j) EXPECT_EQ(pd->GetPointData()->GetArray("abs_f_n")->GetTuple1(j), 3.0);
  EXPECT_EQ(pd->GetFieldData()->GetArray("TimeValue")->GetTuple1(0), 0.1 + 0.2);

  SeriesFrame unknown = f;
  unknown.contacts[0].body_q = 9;
  EXPECT_THROW(contact_polydata(unknown), std::runtime_error);
}

// The branch vectors are the lines' end minus start, so the file alone gives the
// Love–Weber stress σ = Σ f ⊗ l / (A t) (core/love_weber_stress.h) of the frame.
TEST(ParaviewSeries, LinesAndForcesGiveTheLoveWeberStress) {
  const SeriesFrame f = frame();
  const auto pd = contact_polydata(f);
  Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
  vtkNew<vtkIdList> ids;
  for (vtkIdType k = 0; k < pd->GetNumberOfLines(); ++k) {
    pd->GetLines()->GetCellAtId(k, ids);
    double a[3], b[3];  // GetPoint(id) returns one buffer of VTK's: copy each point
    pd->GetPoint(ids->GetId(0), a);
    pd->GetPoint(ids->GetId(ids->GetNumberOfIds() - 1), b);
    const double* force = pd->GetCellData()->GetArray("force")->GetTuple3(k);
    const Eigen::Vector2d fv(force[0], force[1]), l(b[0] - a[0], b[1] - a[1]);
    sum += fv * l.transpose();
  }
  const Eigen::Matrix2d sigma = sum / (f.cell_size.x() * f.cell_size.y() * f.thickness);
  const Eigen::Matrix2d expected = love_weber_stress(f.contacts, 8.0, 0.5);
  EXPECT_LT((sigma - expected).cwiseAbs().maxCoeff(), 1e-15) << sigma << "\n" << expected;
}

TEST(ParaviewSeries, FilesReadBackWithVtksReaderAndTheCollectionsListEveryStep) {
  const fdem::test::TempDir tmp("paraview_series");
  const fs::path dir = tmp.path;
  const Packing p = two_squares();
  ParaviewSeries series((dir / "paraview").string());
  SeriesFrame f = frame();
  series.write(p, f);
  f.step = 1300;
  f.time = 0.45;
  f.grains[0].centre.x() += 0.01;
  series.write(p, f);
  f.time = 0.5;  // the same step again: its entry is replaced, not repeated
  series.write(p, f);
  EXPECT_EQ(series.size(), 2u);

  const auto grains = read_pvd_collection((dir / "paraview" / "grains.pvd").string());
  const auto contacts = read_pvd_collection((dir / "paraview" / "contacts.pvd").string());
  ASSERT_EQ(grains.size(), 2u);
  ASSERT_EQ(contacts.size(), 2u);
  EXPECT_EQ(grains[0].first, 0.1 + 0.2);  // 17 significant digits: the same double
  EXPECT_EQ(grains[1].first, 0.5);
  EXPECT_EQ(grains[1].second, "grains.1300.vtp");
  EXPECT_EQ(contacts[0].second, "contacts.1200.vtp");
  for (const auto& [t, file] : grains) {
    const auto pd = fdem::read_polydata((dir / "paraview" / file).string());
    ASSERT_EQ(pd->GetNumberOfPolys(), 2) << file;
    EXPECT_EQ(pd->GetFieldData()->GetArray("TimeValue")->GetTuple1(0), t);
  }
  const auto last = fdem::read_polydata((dir / "paraview" / "grains.1300.vtp").string());
  const auto built = grain_polydata(p, f);
  ASSERT_EQ(last->GetNumberOfPoints(), built->GetNumberOfPoints());
  for (vtkIdType k = 0; k < built->GetNumberOfPoints(); ++k)  // binary: the same doubles
    for (int d = 0; d < 3; ++d) EXPECT_EQ(last->GetPoint(k)[d], built->GetPoint(k)[d]);
  const auto lines = fdem::read_polydata((dir / "paraview" / "contacts.1300.vtp").string());
  EXPECT_EQ(lines->GetNumberOfLines(), 2);
  EXPECT_EQ(lines->GetCellData()->GetArray("f_t")->GetTuple1(0), 2.0);
  // Written atomically: no temporary file is left.
  for (const auto& e : fs::directory_iterator(dir / "paraview"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();

  // Without contacts: grains only.
  ParaviewSeries only((dir / "grains_only").string(), false);
  only.write(p, f);
  EXPECT_TRUE(fs::exists(dir / "grains_only" / "grains.pvd"));
  EXPECT_FALSE(fs::exists(dir / "grains_only" / "contacts.pvd"));
  EXPECT_FALSE(fs::exists(dir / "grains_only" / "contacts.1300.vtp"));
}

TEST(ParaviewSeries, ACollectionThatIsNotOneIsRefusedNamingTheFile) {
  const fdem::test::TempDir tmp("paraview_bad_pvd");
  const fs::path dir = tmp.path;
  const auto refused = [&](const std::string& name, const std::string& text) {
    const fs::path path = dir / name;
    std::ofstream(path) << text;
    try {
      read_pvd_collection(path.string());
    } catch (const std::runtime_error& e) {
      return std::string(e.what()).find(path.string()) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(refused("cut.pvd", "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\"><Collection>"));
  try {
    read_pvd_collection((dir / "cut.pvd").string());
  } catch (const std::runtime_error& e) {  // the parser's own words, where it stopped
    EXPECT_NE(std::string(e.what()).find("Error parsing XML in stream at line 2"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(refused("poly.pvd", "<VTKFile type=\"PolyData\"><PolyData/></VTKFile>"));
  EXPECT_TRUE(refused("no_time.pvd",
                      "<VTKFile type=\"Collection\"><Collection><DataSet file=\"a.vtp\"/></Collection></VTKFile>"));
  EXPECT_THROW(read_pvd_collection((dir / "absent.pvd").string()), std::runtime_error);
  EXPECT_EQ(read_pvd_collection(
                [&] {
                  const fs::path path = dir / "ok.pvd";
                  std::ofstream(path) << pvd_collection({{0.0, "a.vtp"}, {1e-3, "b.vtp"}});
                  return path.string();
                }())
                .size(),
            2u);
}

TEST(ParaviewSeries, APolyDataFileThatIsNotOneIsRefusedNamingTheFile) {
  const fdem::test::TempDir tmp("paraview_bad_vtp");
  const fs::path dir = tmp.path;
  const std::string cut = (dir / "cut.vtp").string();
  std::ofstream(cut) << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"><PolyData><Piece";
  try {
    fdem::read_polydata(cut);
    ADD_FAILURE() << "a cut .vtp was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(cut), std::string::npos) << e.what();
  }
  EXPECT_THROW(fdem::read_polydata((dir / "absent.vtp").string()), std::runtime_error);
}
