// Hostile inputs that fourier_gen used to accept, or that cost the user data (a red-team
// campaign; docs/reliability.md section 6): each is now refused naming what is wrong, and
// leaves the user's files as they were.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include <fmt/format.h>

#include "core/micro_dump.h"
#include "core/packing_reader.h"
#include "fourier_gen/csv_io.h"
#include "fourier_gen/grain_files.h"
#include "packing_fixture.h"

using namespace fdem;
using fdem::test::run_fourier_gen;
using fdem::test::slurp;
using fdem::test::write_text;
using fdem::test::TempDir;

namespace {

namespace fs = std::filesystem;

// The entries of a folder, sorted.
std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A grain dump of fix fdem/dump (step 100) at the packing's own poses, each first passed
// through `move` (body id = grain id + 1).
std::string grain_dump_of(const std::string& packing, const std::string& path,
                          const std::function<void(GrainRecord&)>& move = [](GrainRecord&) {}) {
  const Packing p = read_packing(packing, {/*contours=*/false});
  GrainDump d;
  d.cell = {100, p.Lx, p.Ly, p.thickness};
  for (const PackingGrain& g : p.grains) {
    GrainRecord r{g.id + 1, g.x, g.y, g.theta, 0.0};
    move(r);
    d.grains.push_back(r);
  }
  write_grain_dump(path, d);
  return path;
}

}  // namespace

// Item 1: `analyze --in F --out F` and `cluster --in F --out F` replaced the user's
// contour with their output. Every output of every subcommand is compared with every
// input, through other spellings of the path and symbolic links too.
TEST(CliSameFile, AnOutputThatIsAnInputIsRefusedAndTheInputKept) {
  TempDir t("same_file");
  std::string out;
  ASSERT_EQ(run_fourier_gen("shape --d3 0.12 --seed 3 --out " + (t / "g.csv"), out, t), 0) << out;
  ASSERT_EQ(run_fourier_gen("analyze --in " + (t / "g.csv") + " --spectrum-out " + (t / "s.txt"), out, t), 0) << out;
  ASSERT_EQ(run_fourier_gen("pack --n 20 --d3 0.12 --seed 2 --out " + (t / "pk"), out, t), 0) << out;
  fs::copy_file(t / "g.csv", t / "tpl.spheres");
  fs::create_directory(t / "sub");
  fs::create_symlink(t / "g.csv", t / "link.csv");
  const std::string g = t / "g.csv";
  const std::vector<std::pair<std::string, std::string>> cases{  // command, the input it must keep
      {"analyze --in " + g + " --out " + g, g},
      {"analyze --in " + g + " --spectrum-out " + (t / "sub/../g.csv"), g},
      {"analyze --in " + g + " --out " + (t / "link.csv"), g},
      {"cluster --in " + g + " --out " + g, g},
      {"cluster --in " + g + " --report " + (t / "link.csv"), g},
      {"cluster --in " + g + " --library " + g, g},
      {"cluster --in " + (t / "tpl.spheres") + " --liggghts " + (t / "tpl"), t / "tpl.spheres"},
      {"cluster --spectrum " + (t / "s.txt") + " --count 1 --out " + (t / "s.txt"), t / "s.txt"},
      {"shape --spectrum " + (t / "s.txt") + " --out " + (t / "s.txt"), t / "s.txt"},
      {"check " + (t / "pk") + " --json " + (t / "pk/packing.json"), t / "pk/packing.json"},
  };
  for (const auto& [cmd, input] : cases) {
    const std::string before = slurp(input);
    EXPECT_NE(run_fourier_gen(cmd, out, t), 0) << cmd;
    EXPECT_NE(out.find("is the same file as the input"), std::string::npos) << cmd << "\n" << out;
    EXPECT_EQ(slurp(input), before) << cmd;
  }
  EXPECT_TRUE(fs::is_symlink(t / "link.csv"));
  EXPECT_FALSE(fs::exists(t / "tpl.fix"));
  // The message names the option and the input it would have replaced.
  EXPECT_NE(run_fourier_gen("cluster --in " + g + " --out " + g, out, t), 0);
  EXPECT_NE(out.find(fmt::format("--out: {} is the same file as the input --in {}", g, g)), std::string::npos) << out;
}

// Item 6: `restate PK DUMP --out OLD --force` wrote its three files into OLD and kept
// OLD's contours.csv, template_library.txt, preview.png, which no longer matched; an
// --out that is the source packing did the same to the source. The folder is now
// replaced whole, and the source is refused.
TEST(CliRestate, ReplacesTheOutputFolderWholeAndNeverTheSource) {
  TempDir t("restate_whole");
  std::string out;
  ASSERT_EQ(run_fourier_gen("pack --n 20 --d3 0.12 --seed 2 --out " + (t / "pk"), out, t), 0) << out;
  ASSERT_EQ(run_fourier_gen("pack --n 20 --d3 0.12 --seed 5 --out " + (t / "old"), out, t), 0) << out;
  const std::string dump = grain_dump_of(t / "pk", t / "grains.100.csv");
  const std::vector<std::string> source = entries(t / "pk");
  const std::string source_json = slurp(t / "pk/packing.json");
  ASSERT_EQ(run_fourier_gen("restate " + (t / "pk") + " " + dump + " --out " + (t / "old") + " --force", out, t), 0)
      << out;
  EXPECT_EQ(entries(t / "old"), (std::vector<std::string>{"circles.csv", "grains.csv", "packing.json"}));
  EXPECT_EQ(slurp(t / "old/grains.csv"), slurp(t / "pk/grains.csv"));  // the packing's own poses
  EXPECT_EQ(entries(t.path.string()), (std::vector<std::string>{"cli.log", "grains.100.csv", "old", "pk"}));
  // The source packing, however spelt, is refused and left as it was.
  fs::create_directory(t / "sub");
  for (const std::string& target : {t / "pk", t / "pk/", t / "sub/../pk"}) {
    EXPECT_NE(run_fourier_gen("restate " + (t / "pk") + " " + dump + " --out " + target + " --force", out, t), 0);
    EXPECT_NE(out.find("--out: " + target + " is the same file as the input packing " + (t / "pk")),
              std::string::npos) << out;
    EXPECT_EQ(entries(t / "pk"), source);
    EXPECT_EQ(slurp(t / "pk/packing.json"), source_json);
  }
  // Without --force an existing folder is refused before any work.
  EXPECT_NE(run_fourier_gen("restate " + (t / "pk") + " " + dump + " --out " + (t / "old"), out, t), 0);
  EXPECT_NE(out.find("exists already"), std::string::npos) << out;
}

// Item 5: a dump with every pose at one point gave a packing of 20 stacked grains, exit
// 0. A restated packing passes the circle-overlap test of check (core/packing_restate.h).
TEST(CliRestate, GrainsStackedAtOnePointAreRefused) {
  TempDir t("restate_stacked");
  std::string out;
  ASSERT_EQ(run_fourier_gen("pack --n 20 --d3 0.12 --seed 2 --out " + (t / "pk"), out, t), 0) << out;
  const Packing p = read_packing(t / "pk", {/*contours=*/false});
  const std::string dump = grain_dump_of(t / "pk", t / "grains.100.csv", [&](GrainRecord& r) {
    r.x = p.Lx / 2;
    r.y = p.Ly / 2;
  });
  EXPECT_NE(run_fourier_gen("restate " + (t / "pk") + " " + dump + " --out " + (t / "stacked"), out, t), 0);
  EXPECT_NE(out.find(dump + ":"), std::string::npos) << out;
  EXPECT_NE(out.find("deeper than grains in contact"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "stacked"));
}

// Item 2: `shape --seed -1` and `--seed 99999999999999999999` both became 2^64 - 1, exit
// 0. Every subcommand with --seed refuses a seed outside 0..2^64-1, naming it; the
// largest one is taken.
TEST(CliSeed, NegativeAndTooLargeSeedsAreRefusedByEverySubcommand) {
  TempDir t("seed");
  std::string out;
  const std::vector<std::string> commands{"shape --d3 0.1 --out " + (t / "g.csv"), "cluster --d3 0.1 --count 1",
                                          "figure --out-dir " + (t / "fig"), "pack --n 20 --d3 0.1 --out " + (t / "pk")};
  for (const std::string& cmd : commands) {
    for (const char* bad : {"-1", "99999999999999999999", "18446744073709551616", "1e3", "+5", ""}) {
      EXPECT_NE(run_fourier_gen(cmd + " --seed '" + bad + "'", out, t), 0) << cmd << " --seed " << bad;
      EXPECT_NE(out.find("--seed: "), std::string::npos) << cmd << " --seed " << bad << "\n" << out;
      EXPECT_NE(out.find(bad), std::string::npos) << out;
    }
    EXPECT_NE(out.find("'' is not a seed: need a whole number in 0..18446744073709551615"), std::string::npos) << out;
  }
  EXPECT_NE(run_fourier_gen("shape --d3 0.1 --seed 18446744073709551616 --out " + (t / "g.csv"), out, t), 0);
  EXPECT_NE(out.find("--seed: '18446744073709551616' is not a seed: need a whole number in 0..18446744073709551615"),
            std::string::npos) << out;
  EXPECT_EQ(entries(t.path.string()), std::vector<std::string>{"cli.log"});
  EXPECT_EQ(run_fourier_gen("shape --d3 0.1 --seed 18446744073709551615 --out " + (t / "g.csv"), out, t), 0) << out;
}

// Item 7: `pack --lloyd -5`, `--angles 0`, `--redraw-quantile 2`, `--max-redraws -1`
// printed the same list of six conditions; a collinear contour gave "polygon_properties:
// zero area" without the file. Each refusal now names the option or file and the value.
TEST(CliRefusals, PackOptionsAndCollinearContoursAreNamed) {
  TempDir t("refusals");
  std::string out;
  for (const auto& [option, says] : std::vector<std::pair<std::string, std::string>>{
           {"--lloyd -5", "pack: --lloyd = -5 must be >= 0"},
           {"--angles 0", "pack: --angles = 0 must be >= 1"},
           {"--redraw-quantile 2", "pack: --redraw-quantile = 2 must be in [0, 1)"},
           {"--max-redraws -1", "pack: --max-redraws = -1 must be >= 0"},
           {"--hard-core -0.5", "pack: --hard-core = -0.5 must be >= 0"},
       }) {
    EXPECT_NE(run_fourier_gen("pack --n 20 --d3 0.1 " + option + " --out " + (t / "pk"), out, t), 0) << option;
    EXPECT_NE(out.find(says), std::string::npos) << option << "\n" << out;
    EXPECT_FALSE(fs::exists(t / "pk")) << option;
  }
  write_text(t / "line.csv", "x,y\n0,0\n1,0\n2,0\n3,0\n");
  for (const std::string cmd : {"cluster", "analyze"}) {
    EXPECT_NE(run_fourier_gen(cmd + " --in " + (t / "line.csv") + " --out " + (t / "o.csv"), out, t), 0) << cmd;
    EXPECT_NE(out.find(t / "line.csv" + ": the contour has zero area (its 4 points lie on one line)"),
              std::string::npos) << cmd << "\n" << out;
    EXPECT_FALSE(fs::exists(t / "o.csv"));
  }
}

// Item 4: a packing.json giving "Lx" twice passed `check` (nlohmann::json keeps the last
// value). A key given twice in any object is refused naming the key and the file.
TEST(CliCheck, AKeyGivenTwiceInPackingJsonIsRefused) {
  TempDir t("json_twice");
  std::string out;
  ASSERT_EQ(run_fourier_gen("pack --n 20 --d3 0.12 --seed 2 --out " + (t / "pk"), out, t), 0) << out;
  const std::string json = slurp(t / "pk/packing.json");
  const std::string json_path = t / "pk/packing.json";
  const std::vector<std::pair<std::string, std::string>> twice{  // the file, what the message says
      {"{\n  \"Lx\": 1.0," + json.substr(json.find('{') + 1), "key \"Lx\" appears twice in the top-level object"},
      {std::string(json).replace(json.find("\"generator\": {") + 14, 0, "\"seed\": 1, \"seed\": 2,"),
       "key \"seed\" appears twice in the object \"generator\""},
  };
  for (const auto& [text, says] : twice) {
    write_text(json_path, text);
    EXPECT_EQ(run_fourier_gen("check " + (t / "pk"), out, t), 1) << text;
    EXPECT_NE(out.find(json_path + ": " + says), std::string::npos) << out;
  }
  write_text(json_path, json);
  EXPECT_EQ(run_fourier_gen("check " + (t / "pk"), out, t), 0) << out;
}

// Item 10: a 4000-point star of 200 lobes, r = r0 (1 + 0.3 cos 200θ), inscribed radius
// 0.7 r0, was refused: "no circle larger than r_min = 0.05 r0 fits". ODEC's circles were
// tangent at edge midpoints only, and every edge of the valleys is a steep flank whose
// circle is narrower than a lobe; the largest circle touches the valleys' vertices. A
// concave vertex whose two edges' circles are below r_min now has one of its own.
// With the valleys on vertices that one circle is the whole cluster, 47 % of the grain:
// below cluster's --min-coverage 0.8, so it is asked for here with --min-coverage 0.
TEST(CliCluster, StarOfTwoHundredLobesIsClustered) {
  TempDir t("star");
  std::string out;
  const double r0 = 0.0065;
  // phase 0: the valleys fall on vertices; 0.3: between two, nearer one.
  for (const double phase : {0.0, 0.3}) {
    std::vector<std::vector<double>> rows;
    for (int k = 0; k < 4000; ++k) {
      const double a = 2 * M_PI * (k + phase) / 4000, r = r0 * (1 + 0.3 * std::cos(200 * a));
      rows.push_back({r * std::cos(a), r * std::sin(a)});
    }
    write_csv(t / "star.csv", {"x", "y"}, rows);
    ASSERT_EQ(run_fourier_gen(fmt::format("cluster --in {} --r0 {} --out {} --min-coverage 0", t / "star.csv", r0,
                                          t / "c.csv"), out, t),
              0) << "phase " << phase << "\n" << out;
    const std::vector<Circle> circles = read_circles_csv(t / "c.csv");
    EXPECT_FALSE(circles.empty());
    if (phase == 0.0) {  // the inscribed circle itself
      ASSERT_EQ(circles.size(), 1u);
      EXPECT_NEAR(circles[0].r, 0.7 * r0, 1e-12);
      EXPECT_LT(circles[0].c.norm(), 1e-12);
      EXPECT_EQ(run_fourier_gen(fmt::format("cluster --in {} --r0 {}", t / "star.csv", r0), out, t), 1);
      EXPECT_NE(out.find("in 1 ODEC circle: the circles cover 0.470 of its area, below --min-coverage 0.80"),
                std::string::npos) << out;
    }
  }
}
