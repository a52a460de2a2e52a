// Hostile inputs that fourier_gen used to accept, or that cost the user data (issue 26,
// part 3; docs/reliability.md section 6): each is now refused naming what is wrong, and
// leaves the user's files as they were.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "packing_fixture.h"

using namespace fdem;
using fdem::test::run_fourier_gen;
using fdem::test::slurp;
using fdem::test::TempDir;

namespace {

namespace fs = std::filesystem;

void write_file(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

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
