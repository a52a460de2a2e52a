#include "core/micro_dump.h"

#include "temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

using namespace fdem;
namespace fs = std::filesystem;

TEST(MicroDump, RoundTripsDoublesExactly) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ContactDump dump{{1200, 0.1 + 1e-17, std::sqrt(2.0) / 10, 1.0}, {}};
  for (int k = 0; k < 50; ++k) {
    Contact c;
    c.body_p = k;
    c.body_q = k + 100;
    c.sphere_p = 10 * k;
    c.sphere_q = 10 * k + 7;
    c.normal = Eigen::Vector2d(u(rng), u(rng)).normalized();
    c.force = {u(rng) * 1e3, u(rng) * 1e-9};
    c.branch = {u(rng) * 0.01, u(rng)};
    c.contact_point = {u(rng), u(rng) * 1e-300};
    dump.contacts.push_back(c);
  }
  const fdem::test::TempDir tmp("micro_dump_contacts");
  const fs::path path = tmp.path / contact_dump_name(1200);
  write_contact_dump(path.string(), dump);
  const ContactDump back = read_contact_dump(path.string());
  EXPECT_EQ(back.cell.step, 1200);
  EXPECT_EQ(back.cell.lx, dump.cell.lx);
  EXPECT_EQ(back.cell.ly, dump.cell.ly);
  ASSERT_EQ(back.contacts.size(), dump.contacts.size());
  for (std::size_t k = 0; k < dump.contacts.size(); ++k) {
    const Contact &a = dump.contacts[k], &b = back.contacts[k];
    EXPECT_EQ(a.body_q, b.body_q);
    EXPECT_EQ(a.sphere_q, b.sphere_q);
    EXPECT_EQ(a.normal, b.normal);
    EXPECT_EQ(a.force, b.force);
    EXPECT_EQ(a.branch, b.branch);
    EXPECT_EQ(a.contact_point, b.contact_point);
  }
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

TEST(MicroDump, GrainDumpRoundTrips) {
  GrainDump dump{{5, 0.2, 0.3, 1.0}, {{1, 0.01, 0.02, -M_PI + 1e-9, 7.123456789012345},
                                      {2, 0.1, 0.2, M_PI, -0.5}}};
  const fdem::test::TempDir tmp("micro_dump_grains");
  const fs::path path = tmp.path / grain_dump_name(5);
  write_grain_dump(path.string(), dump);
  const GrainDump back = read_grain_dump(path.string());
  ASSERT_EQ(back.grains.size(), 2u);
  EXPECT_EQ(back.grains[0].angle, dump.grains[0].angle);
  EXPECT_EQ(back.grains[0].rotation, dump.grains[0].rotation);
  EXPECT_EQ(back.grains[1].id, 2);
}

TEST(MicroDump, BadLineIsReportedWithFileAndLine) {
  const fdem::test::TempDir tmp("micro_dump_bad");
  const fs::path path = tmp.path / grain_dump_name(9);
  {
    std::ofstream out(path);
    out << "# fdem grains step=9 lx=1 ly=1 thickness=1\nid,x,y,angle,rotation\n"
        << "1,0,0,0,0\n2,0,zero,0,0\n";
  }
  try {
    read_grain_dump(path.string());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":4"), std::string::npos) << e.what();
  }
}

TEST(MicroDump, WrongKindOfDumpIsRejected) {
  const fdem::test::TempDir tmp("micro_dump_kind");
  const fs::path dir = tmp.path;
  write_grain_dump((dir / "g.csv").string(), GrainDump{});
  EXPECT_THROW(read_contact_dump((dir / "g.csv").string()), std::runtime_error);
  EXPECT_THROW(read_contact_dump((dir / "missing.csv").string()), std::runtime_error);
}

namespace {
std::string read_error(const fs::path& path, const std::string& text, bool contacts) {
  { std::ofstream(path, std::ios::binary) << text; }
  try {
    if (contacts)
      read_contact_dump(path.string());
    else
      read_grain_dump(path.string());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

// "Nothing wrong accepted": NaN, infinities, numbers with trailing text, fractional ids
// and non-positive cell sizes are refused with file:line and the value.
TEST(MicroDump, NonFiniteAndMalformedValuesAreRefusedWithFileLineAndValue) {
  const fdem::test::TempDir tmp("micro_dump_nonfinite");
  const fs::path dir = tmp.path;
  const std::string g = "# fdem grains step=9 lx=1 ly=1 thickness=1\nid,x,y,angle,rotation\n";
  const fs::path gp = dir / "grains.9.csv";
  std::string e = read_error(gp, g + "1,0,0,0,0\n2,0.5,nan,0,0\n", false);
  EXPECT_NE(e.find(gp.string() + ":4: column 'y': 'nan' is not a finite number"), std::string::npos) << e;
  e = read_error(gp, g + "1,0,0,0,-inf\n", false);
  EXPECT_NE(e.find(":3: column 'rotation': '-inf'"), std::string::npos) << e;
  e = read_error(gp, g + "1,0,0,0,1e999\n", false);
  EXPECT_NE(e.find(":3: column 'rotation': '1e999'"), std::string::npos) << e;
  e = read_error(gp, g + "1,0.5abc,0,0,0\n", false);
  EXPECT_NE(e.find(":3: column 'x': '0.5abc'"), std::string::npos) << e;
  e = read_error(gp, g + "1.5,0,0,0,0\n", false);
  EXPECT_NE(e.find(":3: column 'id': '1.5' is not an integer"), std::string::npos) << e;
  e = read_error(gp, "# fdem grains step=9 lx=nan ly=1 thickness=1\nid,x,y,angle,rotation\n", false);
  EXPECT_NE(e.find(":1: lx = nan"), std::string::npos) << e;
  e = read_error(gp, "# fdem grains step=9 lx=1 ly=0 thickness=1\nid,x,y,angle,rotation\n", false);
  EXPECT_NE(e.find(":1: ly = 0"), std::string::npos) << e;
  const fs::path cp = dir / "contacts.9.csv";
  e = read_error(cp,
                 "# fdem contacts step=9 lx=1 ly=1 thickness=1\n"
                 "body_p,body_q,sphere_p,sphere_q,nx,ny,fx,fy,branch_x,branch_y,cpoint_x,cpoint_y\n"
                 "1,2,3,4,1,0,NaN,0,0.1,0,0.05,0\n",
                 true);
  EXPECT_NE(e.find(cp.string() + ":3: column 'fx': 'NaN'"), std::string::npos) << e;
}

TEST(MicroDump, CrlfLineEndsAreRead) {
  const fdem::test::TempDir tmp("micro_dump_crlf");
  const fs::path path = tmp.path / grain_dump_name(9);
  {
    std::ofstream out(path, std::ios::binary);
    out << "# fdem grains step=9 lx=1 ly=2 thickness=1\r\nid,x,y,angle,rotation\r\n1,0.25,0,0,0.5\r\n\r\n";
  }
  const GrainDump d = read_grain_dump(path.string());
  ASSERT_EQ(d.grains.size(), 1u);
  EXPECT_EQ(d.cell.ly, 2.0);
  EXPECT_EQ(d.grains[0].x, 0.25);
  EXPECT_EQ(d.grains[0].rotation, 0.5);
}
