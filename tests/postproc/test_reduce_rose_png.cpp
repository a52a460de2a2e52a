// fdem_reduce --rose-png (docs/fdem_reduce.md): every rose.<step>.csv gets its rose diagram
// drawn, rose.<step>.png (postproc/figures/rose_diagram.gp: contact normals, normal and
// tangential forces in polar form with their fits), within the same all-or-nothing
// commit as the CSVs: a plot that cannot be drawn leaves the output folder as it was.
#include "core/micro_dump.h"
#include "temp_dir.h"    // tests/core
#include "test_files.h"  // tests/core

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

using namespace fdem;
namespace fs = std::filesystem;

namespace {

// A test folder with the dumps/ subfolder fdem_reduce reads.
struct Dir : fdem::test::TempDir {
  explicit Dir(const std::string& tag) : TempDir("reduce_rose_" + tag) { fs::create_directories(path / "dumps"); }
};

int reduce(const std::string& args, std::string& out, const Dir& d) {
  const std::string log = d / "reduce.log";
  const int rc = std::system(fmt::format("timeout 120 {} {} > {} 2>&1", FDEM_REDUCE_EXE, args, log).c_str());
  out = fdem::test::slurp(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Twelve bodies on a ring, each touching the next (body_p < body_q), with friction.
void write_step(const Dir& d, std::int64_t step) {
  const CellHeader cell{step, 0.3, 0.3, 1.0};
  ContactDump contacts{cell, {}};
  GrainDump grains{cell, {}};
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    grains.grains.push_back({i + 1, 0.15 + 0.05 * std::cos(a), 0.15 + 0.05 * std::sin(a), 0.0, 0.0});
  }
  for (int i = 0; i + 1 < n; ++i) {
    Contact c;
    c.body_p = i + 1;
    c.body_q = i + 2;
    c.sphere_p = 10 * i;
    c.sphere_q = 10 * (i + 1);
    const double b = 2 * M_PI * (i + 0.5) / n + M_PI / 2;
    c.normal = {std::cos(b), std::sin(b)};
    const Eigen::Vector2d t(-c.normal.y(), c.normal.x());
    c.force = (100.0 + 10 * i) * c.normal + 20.0 * t;
    c.branch = 0.026 * c.normal;
    c.contact_point = 0.013 * c.normal;
    contacts.contacts.push_back(c);
  }
  write_contact_dump(d / ("dumps/" + contact_dump_name(step)), contacts);
  write_grain_dump(d / ("dumps/" + grain_dump_name(step)), grains);
}

bool is_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && std::string(sig, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

}  // namespace

TEST(ReduceRosePng, EveryStepGetsItsRoseDiagramDrawn) {
  Dir d("draw");
  write_step(d, 100);
  write_step(d, 200);
  std::string out;
  ASSERT_EQ(reduce(fmt::format("{} -o {} --rose-png", d / "dumps", d / "out"), out, d), 0) << out;
  for (int step : {100, 200}) {
    EXPECT_TRUE(fs::exists(d / fmt::format("out/rose.{}.csv", step)));
    EXPECT_TRUE(is_png(d / fmt::format("out/rose.{}.png", step))) << step << "\n" << out;
  }
}

TEST(ReduceRosePng, APlotThatCannotBeDrawnLeavesTheFolderAsItWas) {
  Dir d("fail");
  write_step(d, 100);
  fs::create_directories(d / "scripts");
  std::ofstream(d / "scripts/rose_diagram.gp") << "this is not gnuplot\n";
  std::string out;
  EXPECT_EQ(reduce(fmt::format("{} -o {} --rose-png --figure-scripts {}", d / "dumps", d / "out", d / "scripts"), out, d), 1);
  EXPECT_NE(out.find("--rose-png: gnuplot"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "out/micro.csv")) << out;
  EXPECT_FALSE(fs::exists(d / "out/rose.100.csv")) << out;
  EXPECT_EQ(reduce(fmt::format("{} -o {} --rose-png --rose-bins 0", d / "dumps", d / "out"), out, d), 1);
  EXPECT_NE(out.find("--rose-png needs the rose diagrams"), std::string::npos) << out;
}
