// core/packing_validation.h, the one validation of a packing folder behind `fourier_gen
// check` and fdem/insert: a folder written by `fourier_gen pack` passes; each kind of
// inconsistency injected into a copy of it is named with file:line and the value.
#include "core/packing_validation.h"
#include "core/csv_table.h"
#include "fourier_gen/csv_io.h"
#include "packing_fixture.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>

namespace fdem {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

// One generated folder per test binary, copied for each case.
const std::string& generated(int n = 60) {
  static TempDir tmp("validation_src");
  static std::string dir;
  if (dir.empty()) {
    std::string out;
    const std::string d = tmp / "pack";
    const int rc = test::run_fourier_gen(fmt::format("pack --n {} --d3 0.12 --seed 5 --out {}", n, d), out, tmp);
    if (rc != 0) throw std::runtime_error("fourier_gen pack failed: " + out);
    dir = d;
  }
  return dir;
}

std::string copy_of_generated(const TempDir& tmp) {
  const std::string d = tmp / "p";
  fs::copy(generated(), d, fs::copy_options::recursive);
  return d;
}

std::string all_messages(const PackingCheck& c) { return problems_text(c.problems, 1000, ""); }

// Some problem's message contains every fragment.
bool has_problem(const PackingCheck& c, const std::vector<std::string>& fragments) {
  for (const PackingProblem& p : c.problems) {
    const std::string m = p.message();
    bool all = true;
    for (const std::string& f : fragments) all = all && m.find(f) != std::string::npos;
    if (all) return true;
  }
  return false;
}

// Edits one row (by grain id in column 0) of a CSV of the folder; returns its line.
int edit_row(const std::string& path, int id, const std::function<void(std::vector<double>&)>& f) {
  CsvTable t = read_csv_table(path);
  int line = 0;
  for (std::size_t k = 0; k < t.rows.size(); ++k)
    if (t.rows[k][0] == id) {
      f(t.rows[k]);
      line = t.lines[k];
      break;
    }
  write_csv(path, t.header, t.rows);
  return line;
}

void replace_in_file(const std::string& path, const std::regex& re, const std::string& with) {
  const std::string text = test::slurp(path);
  const std::string out = std::regex_replace(text, re, with, std::regex_constants::format_first_only);
  ASSERT_NE(out, text) << "nothing replaced in " << path;
  std::ofstream(path) << out;
}

int line_of(const std::string& path, const std::string& fragment) {
  std::ifstream in(path);
  std::string line;
  for (int k = 1; std::getline(in, line); ++k)
    if (line.find(fragment) != std::string::npos) return k;
  return 0;
}

TEST(PackingValidation, GeneratedFolderPasses) {
  const PackingCheck c = check_packing(generated(), {true});
  EXPECT_TRUE(c.readable);
  EXPECT_TRUE(c.contours_checked);
  EXPECT_TRUE(c.problems.empty()) << all_messages(c);
  EXPECT_EQ(c.packing.grains.size(), 60u);
}

TEST(PackingValidation, CircleOutsideItsGrain) {
  TempDir tmp("val_circle");
  const std::string d = copy_of_generated(tmp);
  const int line = edit_row(d + "/circles.csv", 3, [](std::vector<double>& r) { r[1] += 0.02; });
  const PackingCheck c = check_packing(d);
  EXPECT_TRUE(has_problem(c, {d + "/circles.csv:" + std::to_string(line) + ": circle of grain 3",
                              "m outside its grain's contour (contours.csv:"}))
      << all_messages(c);
  // The template library (grain frame) no longer matches either.
  EXPECT_TRUE(has_problem(c, {"template_library.txt:", "template 3: circle 0", "differs from circles.csv:"}))
      << all_messages(c);
}

TEST(PackingValidation, CircleOutsideItsGrainWithoutContours) {
  // Without contours.csv (and not listed) the circle still cannot lie in its grain: its
  // polar moment about the centroid exceeds the grain's inertia.
  TempDir tmp("val_circle_nc");
  const std::string d = copy_of_generated(tmp);
  fs::remove(d + "/contours.csv");
  replace_in_file(d + "/packing.json", std::regex("\"contours\": \"contours.csv\",\\s*"), "");
  fs::remove(d + "/template_library.txt");
  replace_in_file(d + "/packing.json", std::regex(",?\\s*\"template_library\": \"template_library.txt\""), "");
  EXPECT_TRUE(check_packing(d).problems.empty()) << all_messages(check_packing(d));
  const int line = edit_row(d + "/circles.csv", 3, [](std::vector<double>& r) { r[1] += 0.02; });
  const PackingCheck c = check_packing(d);
  EXPECT_TRUE(has_problem(c, {d + "/circles.csv:" + std::to_string(line) + ": circle of grain 3",
                              "exceeds the grain's inertia", "cannot lie inside the grain"}))
      << all_messages(c);
  // `fourier_gen check` needs the contours whatever packing.json lists.
  EXPECT_TRUE(has_problem(check_packing(d, {true}), {d + "/contours.csv: missing"}));
}

TEST(PackingValidation, MassTimesTen) {
  TempDir tmp("val_mass");
  const std::string d = copy_of_generated(tmp);
  double mass = 0;
  const int line = edit_row(d + "/grains.csv", 5, [&](std::vector<double>& r) { mass = r[6] *= 10; });
  const PackingCheck c = check_packing(d);
  EXPECT_TRUE(has_problem(c, {d + "/grains.csv:" + std::to_string(line) + ": grain 5: mass " + fmt::format("{}", mass),
                              "differs from area·thickness·density"}))
      << all_messages(c);
}

TEST(PackingValidation, InertiaNotTheContours) {
  TempDir tmp("val_inertia");
  const std::string d = copy_of_generated(tmp);
  const int line = edit_row(d + "/grains.csv", 7, [](std::vector<double>& r) { r[7] *= 1.5; });
  const PackingCheck c = check_packing(d);
  EXPECT_TRUE(has_problem(c, {d + "/grains.csv:" + std::to_string(line) + ": grain 7: inertia",
                              "differs from its contour's polar moment·thickness·density"}))
      << all_messages(c);
  EXPECT_TRUE(has_problem(c, {"template 7: inertia Izz = ", "of grains.csv:" + std::to_string(line)})) << all_messages(c);
}

TEST(PackingValidation, R0NotTheContoursNorTheStats) {
  TempDir tmp("val_r0");
  const std::string d = copy_of_generated(tmp);
  const int line = edit_row(d + "/grains.csv", 2, [](std::vector<double>& r) { r[4] = 0.05; });
  const PackingCheck c = check_packing(d);
  const std::string at = d + "/grains.csv:" + std::to_string(line) + ": grain 2: r0 = 0.05";
  EXPECT_TRUE(has_problem(c, {at, "is not its contour's mean radius"})) << all_messages(c);
  EXPECT_TRUE(has_problem(c, {at, "is outside [0.006, ", "], the range that packing.json stats.r0 gives"}))
      << all_messages(c);
  EXPECT_TRUE(has_problem(c, {"packing.json:", "stats.r0.mean ="})) << all_messages(c);
}

TEST(PackingValidation, UnknownFormatOrVersion) {
  TempDir tmp("val_format");
  const std::string d = copy_of_generated(tmp);
  replace_in_file(d + "/packing.json", std::regex("\"format\": \"fdem_packing\""), "\"format\": \"fdem_packing_v2\"");
  replace_in_file(d + "/packing.json", std::regex("\"format_version\": 1"), "\"format_version\": 2");
  const PackingCheck c = check_packing(d);
  const std::string json = d + "/packing.json";
  EXPECT_TRUE(has_problem(c, {json + ":" + std::to_string(line_of(json, "\"format\"")) +
                              ": unknown \"format\" \"fdem_packing_v2\" (expected \"fdem_packing\")"}))
      << all_messages(c);
  EXPECT_TRUE(has_problem(c, {json + ":" + std::to_string(line_of(json, "\"format_version\"")) +
                              ": unknown \"format_version\" 2 (this version reads 1)"}))
      << all_messages(c);
  // Missing altogether: not a packing folder either.
  replace_in_file(json, std::regex("\"format\": \"fdem_packing_v2\",\\s*"), "");
  EXPECT_TRUE(has_problem(check_packing(d), {json + ": missing \"format\""})) << all_messages(check_packing(d));
}

TEST(PackingValidation, MissingOrWrongTemplateLibrary) {
  TempDir tmp("val_templates");
  {
    const std::string d = copy_of_generated(tmp);
    fs::remove(d + "/template_library.txt");
    const PackingCheck c = check_packing(d);
    const std::string json = d + "/packing.json";
    EXPECT_TRUE(has_problem(c, {d + "/template_library.txt: missing, or not a regular file (packing.json:" +
                                std::to_string(line_of(json, "\"template_library\"")) +
                                " lists it as files.template_library)"}))
        << all_messages(c);
    fs::remove_all(d);
  }
  {
    // r0 of template 1 changed; one template dropped (count and entry).
    const std::string d = copy_of_generated(tmp);
    const std::string lib = d + "/template_library.txt";
    replace_in_file(lib, std::regex("\ntemplate 1 r0 [^ ]+ "), "\ntemplate 1 r0 0.0065 ");
    const int line = line_of(lib, "template 1 r0");
    const PackingCheck c = check_packing(d);
    EXPECT_TRUE(has_problem(c, {lib + ":" + std::to_string(line) + ": template 1: r0 = 0.0065 differs from r0 = ", "of grains.csv:3"}))
        << all_messages(c);
    fs::remove_all(d);
  }
  {
    // A library of another packing (other seed): same count, nothing else matches.
    const std::string d = copy_of_generated(tmp);
    std::string out;
    ASSERT_EQ(test::run_fourier_gen("pack --n 60 --d3 0.12 --seed 6 --out " + tmp / "other", out, tmp), 0) << out;
    fs::copy_file(tmp / "other/template_library.txt", d + "/template_library.txt", fs::copy_options::overwrite_existing);
    const PackingCheck c = check_packing(d);
    EXPECT_TRUE(has_problem(c, {d + "/template_library.txt:", "template 0: area"})) << all_messages(c);
    EXPECT_TRUE(has_problem(c, {"template 0: contour vertex 0 is at"})) << all_messages(c);
  }
  {
    // A wrong library in a folder whose packing.json does not list one is still checked.
    TempDir t2("val_templates_count");
    const std::string d = copy_of_generated(t2);
    const std::string lib = d + "/template_library.txt";
    replace_in_file(lib, std::regex("\ncount 60\n"), "\ncount 59\n");
    const PackingCheck c = check_packing(d);
    EXPECT_TRUE(has_problem(c, {lib + ": holds 59 templates, grains.csv 60 grains"})) << all_messages(c);
    EXPECT_TRUE(has_problem(c, {lib + ": no template for grain 59 (grains.csv:61"})) << all_messages(c);
  }
}

TEST(PackingValidation, OverlappingGrainsAndUnusableContours) {
  TempDir tmp("val_overlap");
  const std::string d = copy_of_generated(tmp);
  // Grain 1's contour moved onto grain 0 (both contain their centroids).
  const Packing p = read_packing(d);
  const Vec2 shift = Vec2(p.grains[0].x, p.grains[0].y) + Vec2(0.3 * p.grains[0].r0, 0) -
                     Vec2(p.grains[1].x, p.grains[1].y);
  CsvTable contours = read_csv_table(d + "/contours.csv");
  for (auto& row : contours.rows)
    if (row[0] == 1) {
      row[1] += shift.x();
      row[2] += shift.y();
    }
  write_csv(d + "/contours.csv", contours.header, contours.rows);
  const PackingCheck c = check_packing(d);
  ASSERT_TRUE(c.contours_checked);
  ASSERT_FALSE(c.overlaps.empty());
  EXPECT_TRUE(has_problem(c, {d + "/contours.csv:" + std::to_string(p.contour_lines[0]) + ": grains 0 and 1 overlap"}))
      << all_messages(c);
  // A self-crossing contour: named, and the overlap test is not run on it.
  CsvTable t = read_csv_table(d + "/contours.csv");
  std::swap(t.rows[10][1], t.rows[70][1]);
  std::swap(t.rows[10][2], t.rows[70][2]);
  write_csv(d + "/contours.csv", t.header, t.rows);
  const PackingCheck c2 = check_packing(d);
  EXPECT_FALSE(c2.contours_checked);
  EXPECT_TRUE(has_problem(c2, {d + "/contours.csv:2: grain 0: its contour (128 vertices) is not simple"}))
      << all_messages(c2);
  EXPECT_TRUE(has_problem(c2, {"overlaps between grains not tested"})) << all_messages(c2);
}

TEST(PackingValidation, ReaderErrorsBecomeOneProblemWithFileAndLine) {
  TempDir tmp("val_reader");
  const std::string d = copy_of_generated(tmp);
  CsvTable t = read_csv_table(d + "/circles.csv");
  t.rows[4][0] = 600;
  write_csv(d + "/circles.csv", t.header, t.rows);
  const PackingCheck c = check_packing(d);
  EXPECT_FALSE(c.readable);
  ASSERT_EQ(c.problems.size(), 1u) << all_messages(c);
  EXPECT_EQ(c.problems[0].file, d + "/circles.csv");
  EXPECT_EQ(c.problems[0].line, 6);
  EXPECT_EQ(c.problems[0].message(), d + "/circles.csv:6: id 600 is not a grain id (0..59)");
}

TEST(PackingValidation, CheckCliListsTheProblemsAndFails) {
  TempDir tmp("val_cli");
  const std::string d = copy_of_generated(tmp);
  const int line = edit_row(d + "/grains.csv", 5, [](std::vector<double>& r) { r[6] *= 10; });
  std::string out;
  EXPECT_EQ(test::run_fourier_gen("check " + d + " --json " + tmp / "c.json", out, tmp), 1) << out;
  EXPECT_NE(out.find(d + "/grains.csv:" + std::to_string(line) + ": grain 5: mass"), std::string::npos) << out;
  EXPECT_NE(out.find("problems: 2"), std::string::npos) << out;  // grains.csv and the template library
  const auto j = nlohmann::json::parse(test::slurp(tmp / "c.json"));
  EXPECT_EQ(j["problems"].size(), 2u);
}

// 2500 grains (the study's size): the whole validation, reading included, in well under
// a second of CPU time (the overlap test uses a cell list).
TEST(PackingValidation, TwoThousandFiveHundredGrainsInWellUnderASecond) {
  TempDir tmp("val_2500");
  std::string out;
  ASSERT_EQ(test::run_fourier_gen("pack --n 2500 --d3 0.12 --seed 3 --out " + tmp / "p", out, tmp), 0) << out;
  const std::clock_t t0 = std::clock();
  const PackingCheck c = check_packing(tmp / "p", {true});
  const double cpu = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
  EXPECT_TRUE(c.problems.empty()) << all_messages(c);
  EXPECT_TRUE(c.contours_checked);
  RecordProperty("cpu_seconds", std::to_string(cpu));
  std::printf("check_packing of 2500 grains: %.3f s CPU\n", cpu);
  EXPECT_LT(cpu, 0.6);
}

}  // namespace
}  // namespace fdem
