// The template library round-trips exactly and rejects malformed files clearly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/fourier_contour.h"
#include "core/grain_template_library.h"
#include "temp_dir.h"

using namespace fdem;

namespace {
std::vector<TemplateEntry> sample_entries() {
  SpectrumLaw law;
  law.d3 = 0.12;
  std::mt19937_64 rng(4);
  std::vector<TemplateEntry> v;
  for (int id : {0, 7}) {
    const Polygon c = grain_contour(random_grain_shape(spectrum_from_law(law), rng), 0.0065);
    v.push_back(make_template_entry(id, c, 0.0065, {{Vec2(1e-4, -2e-4), 0.005}, {Vec2(-0.002, 0.001), 0.003}}));
  }
  return v;
}
std::string read_error(const std::string& text) {
  const fdem::test::TempDir dir("tl_bad");
  const std::string p = dir / "bad.txt";
  std::ofstream(p) << text;
  try {
    read_template_library(p);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(TemplateLibrary, RoundTripIsExact) {
  const auto in = sample_entries();
  EXPECT_NEAR(in[0].body.mass, in[0].area * 1.0 * 2650.0, 1e-15);
  const fdem::test::TempDir dir("tl_lib");
  const std::string p = dir / "lib.txt";
  write_template_library(p, in);
  const auto out = read_template_library(p);
  ASSERT_EQ(out.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(out[k].id, in[k].id);
    EXPECT_EQ(out[k].area, in[k].area);
    EXPECT_EQ(out[k].body.mass, in[k].body.mass);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(out[k].body.inertia_tensor[i], in[k].body.inertia_tensor[i]);
    ASSERT_EQ(out[k].contour.size(), in[k].contour.size());
    for (std::size_t i = 0; i < in[k].contour.size(); ++i) EXPECT_EQ(out[k].contour[i], in[k].contour[i]);
    ASSERT_EQ(out[k].circles.size(), 2u);
    EXPECT_EQ(out[k].circles[1].c, in[k].circles[1].c);
    EXPECT_EQ(out[k].circles[1].r, in[k].circles[1].r);
  }
}

TEST(TemplateLibrary, WriterRejectsBadEntries) {
  auto v = sample_entries();
  v[1].id = v[0].id;
  const fdem::test::TempDir dir("tl_dup");
  const std::string p = dir / "dup.txt";
  EXPECT_THROW(write_template_library(p, v), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(p));
  Polygon off = v[0].contour;
  for (Vec2& x : off) x += Vec2(1e-3, 0);
  EXPECT_THROW(make_template_entry(0, off, 0.0065, {}), std::invalid_argument);
}

TEST(TemplateLibrary, ReaderNamesLineAndProblem) {
  EXPECT_NE(read_error("nonsense 1\n").find(":1:"), std::string::npos);
  EXPECT_NE(read_error("fdem_template_library 2\n").find("version 2"), std::string::npos);
  const std::string head = "fdem_template_library 1\ncount 1\n";
  const std::string tl = "template 0 r0 1 thickness 1 density 2650 area 3 mass 7950 inertia 1 0 0 1 0 2 contour 3 circles 1\n";
  EXPECT_EQ(read_error(head + tl + "0 0\n1 0\n0 1\n0.2 0.2 0.1\n"), "");
  EXPECT_NE(read_error(head + tl + "0 0\n1 0\n0 1\n0.2 0.2 -0.1\n").find(":7: r = -0.1"), std::string::npos);
  EXPECT_NE(read_error(head + tl + "0 0\n1 x\n").find(":5:"), std::string::npos);
  EXPECT_NE(read_error(head + tl + "0 0\n1 0\n").find("end of file"), std::string::npos);
  EXPECT_NE(read_error(head + "template 0 r0 -1").find("r0 = -1"), std::string::npos);
  // docs/reliability.md section 5: counts sized vectors before their lines were read
  // (2^31 - 1 contour points: 32 GB zeroed; a count of 2^63 - 1: "vector::reserve").
  const std::string big = "template 0 r0 1 thickness 1 density 2650 area 3 mass 7950 inertia 1 0 0 1 0 2 contour 2147483647 circles 1\n";
  EXPECT_NE(read_error(head + big + "0 0\n1 0\n0 1\n").find(":6: unexpected end of file, expecting contour point"),
            std::string::npos);
  EXPECT_NE(read_error("fdem_template_library 1\ncount 9223372036854775807\n" + tl + "0 0\n1 0\n0 1\n0.2 0.2 0.1\n")
                .find(":7: unexpected end of file, expecting template line"),
            std::string::npos);
}
