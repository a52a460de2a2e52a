#include "core/micro_dump.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

using namespace fdem;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("fdem_test_micro_dump_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
}  // namespace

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
  const fs::path path = temp_dir("contacts") / contact_dump_name(1200);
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
  const fs::path path = temp_dir("grains") / grain_dump_name(5);
  write_grain_dump(path.string(), dump);
  const GrainDump back = read_grain_dump(path.string());
  ASSERT_EQ(back.grains.size(), 2u);
  EXPECT_EQ(back.grains[0].angle, dump.grains[0].angle);
  EXPECT_EQ(back.grains[0].rotation, dump.grains[0].rotation);
  EXPECT_EQ(back.grains[1].id, 2);
}

TEST(MicroDump, BadLineIsReportedWithFileAndLine) {
  const fs::path path = temp_dir("bad") / grain_dump_name(9);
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
  const fs::path dir = temp_dir("kind");
  write_grain_dump((dir / "g.csv").string(), GrainDump{});
  EXPECT_THROW(read_contact_dump((dir / "g.csv").string()), std::runtime_error);
  EXPECT_THROW(read_contact_dump((dir / "missing.csv").string()), std::runtime_error);
}
