// Placing the packing's contours at a grain dump (rotation about the centroid, new
// centroid), and the gnuplot / VTK / ParaView texts made from them.
#include "postproc/study/rotation_snapshot.h"

#include "temp_dir.h"      // tests/core
#include "test_packing.h"  // tests/plugin: packing folders written by the tests

#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace fdem;
using namespace fdem::study;
namespace fs = std::filesystem;

namespace {

// One unit square grain centred at (1, 1) with orientation 0.3 rad.
Packing one_square() {
  Packing p;
  p.Lx = p.Ly = 4;
  PackingGrain g;
  g.id = 0;
  g.x = g.y = 1;
  g.theta = 0.3;
  p.grains.push_back(g);
  p.contours.push_back({{0.5, 0.5}, {1.5, 0.5}, {1.5, 1.5}, {0.5, 1.5}});
  return p;
}

}  // namespace

TEST(StudySnapshot, ContourTurnsByTheChangeOfAngleAndFollowsTheCentroid) {
  GrainDump d;
  d.cell.step = 7;
  d.grains.push_back({1, 3.0, 2.0, 0.3 + M_PI / 2, 1.25});  // body 1 = grain 0
  const auto placed = place_grains(one_square(), d);
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_DOUBLE_EQ(placed[0].rotation, 1.25);
  // (0.5, 0.5) is (−0.5, −0.5) from the centroid; a quarter turn maps it to (0.5, −0.5).
  EXPECT_NEAR(placed[0].contour[0].x(), 3.5, 1e-12);
  EXPECT_NEAR(placed[0].contour[0].y(), 1.5, 1e-12);
  EXPECT_NEAR(placed[0].contour[2].x(), 2.5, 1e-12);
  EXPECT_NEAR(placed[0].contour[2].y(), 2.5, 1e-12);
}

TEST(StudySnapshot, UnknownBodyIsAnError) {
  GrainDump d;
  d.grains.push_back({5, 0, 0, 0, 0});
  EXPECT_THROW(place_grains(one_square(), d), std::runtime_error);
}

TEST(StudySnapshot, TextsHaveOnePolygonPerGrain) {
  GrainDump d;
  d.grains.push_back({1, 1, 1, 0.3, -0.5});
  const auto placed = place_grains(one_square(), d);
  const std::string gp = gnuplot_polygons(placed);
  EXPECT_EQ(std::count(gp.begin(), gp.end(), '\n'), 6);  // 4 vertices + closing + blank
  EXPECT_NE(gp.find("-0.5"), std::string::npos);
  // The series' PolyData of the dump (postproc/paraview/paraview_series.h): the same
  // contour, the rotation as cell data, no velocities (a grain dump has none).
  const auto pd = grain_polydata(one_square(), dump_frame(d, nullptr));
  ASSERT_EQ(pd->GetNumberOfPolys(), 1);
  ASSERT_EQ(pd->GetNumberOfPoints(), 4);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(pd->GetPoint(k)[0], placed[0].contour[k].x(), 1e-15);
    EXPECT_NEAR(pd->GetPoint(k)[1], placed[0].contour[k].y(), 1e-15);
  }
  ASSERT_NE(pd->GetCellData()->GetArray("rotation"), nullptr);
  EXPECT_EQ(pd->GetCellData()->GetArray("rotation")->GetTuple1(0), -0.5);
  EXPECT_EQ(pd->GetCellData()->GetArray("velocity"), nullptr);
  const std::string pvd = pvd_collection({{100, "grains.100.vtp"}, {200, "grains.200.vtp"}});
  EXPECT_NE(pvd.find("timestep=\"200\" part=\"0\" file=\"grains.200.vtp\""), std::string::npos);
}

TEST(StudySnapshot, DumpsOfAllAttemptsAreFoundInStepOrder) {
  const fdem::test::TempDir tmp("snapshot");
  const fs::path c = tmp.path;
  fs::create_directories(c / "run" / "dumps");
  fs::create_directories(c / "resume2" / "dumps");
  for (const char* f : {"run/dumps/grains.100.csv", "run/dumps/grains.200.csv",
                        "run/dumps/contacts.100.csv", "resume2/dumps/grains.200.csv",
                        "resume2/dumps/grains.300.csv"})
    std::ofstream(c / f) << "x\n";
  const auto dumps = find_grain_dumps(c.string());
  ASSERT_EQ(dumps.size(), 3u);
  EXPECT_EQ(dumps[0].first, 100);
  EXPECT_EQ(dumps[2].first, 300);
  EXPECT_NE(dumps[1].second.find("resume2"), std::string::npos);  // the later attempt wins
}

// The study's series from a case's dumps (CASE/run/dumps, as fix fdem/dump writes them):
// the same files as fix fdem/vtk's (postproc/paraview/paraview_series.h), read back with
// VTK's reader, the contacts from the contact dumps, time = the step.
TEST(StudySnapshot, SeriesOfTheDumpsHasTheGrainsAndTheContactNetwork) {
  const fdem::test::TempDir tmp("series");
  const fs::path c = tmp.path;
  fdem::test::PlacedPolygon a{fdem::test::square_outline(0.5e-3), {{{0.0, 0.0}, 0.4e-3}}, 1e-3, 1e-3, 0.3};
  fdem::test::PlacedPolygon b = a;
  b.x = 2e-3;
  b.theta = 0.0;
  fdem::test::write_polygon_packing((c / "packing").string(), 4e-3, 4e-3, {a, b});
  fs::create_directories(c / "run" / "dumps");
  for (long step : {100, 200}) {
    const CellHeader cell{step, 4e-3, 4e-3, 1.0};
    GrainDump g{cell, {{1, 1e-3, 1e-3, 0.3 + 0.001 * step, 0.001 * step}, {2, 2e-3, 1e-3, 0.0, 0.0}}};
    write_grain_dump((c / "run" / "dumps" / grain_dump_name(step)).string(), g);
    Contact k;
    k.body_p = 1;
    k.body_q = 2;
    k.normal = {1, 0};
    k.force = {5, 1};
    k.branch = {1e-3, 0};
    k.contact_point = {0.5e-3, 0};
    write_contact_dump((c / "run" / "dumps" / contact_dump_name(step)).string(), {cell, {k}});
  }
  ASSERT_EQ(write_paraview_series(c.string()), 2u);
  const auto grains = read_pvd_collection((c / "paraview" / "grains.pvd").string());
  const auto contacts = read_pvd_collection((c / "paraview" / "contacts.pvd").string());
  ASSERT_EQ(grains.size(), 2u);
  ASSERT_EQ(contacts.size(), 2u);
  EXPECT_EQ(grains[1].first, 200.0);
  EXPECT_EQ(contacts[1].second, "contacts.200.vtp");
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName((c / "paraview" / "grains.200.vtp").c_str());
  r->Update();
  ASSERT_EQ(r->GetOutput()->GetNumberOfPolys(), 2);
  EXPECT_EQ(r->GetOutput()->GetCellData()->GetArray("rotation")->GetTuple1(0), 0.2);
  vtkNew<vtkXMLPolyDataReader> l;
  l->SetFileName((c / "paraview" / "contacts.100.vtp").c_str());
  l->Update();
  ASSERT_EQ(l->GetOutput()->GetNumberOfLines(), 1);
  EXPECT_EQ(l->GetOutput()->GetCellData()->GetArray("f_n")->GetTuple1(0), 5.0);
  EXPECT_EQ(l->GetOutput()->GetFieldData()->GetArray("TimeValue")->GetTuple1(0), 100.0);

  // Without a contact dump for every grain dump: the grains only.
  fs::remove(c / "run" / "dumps" / contact_dump_name(200));
  fs::remove_all(c / "paraview");
  ASSERT_EQ(write_paraview_series(c.string()), 2u);
  EXPECT_TRUE(fs::exists(c / "paraview" / "grains.pvd"));
  EXPECT_FALSE(fs::exists(c / "paraview" / "contacts.pvd"));
}
