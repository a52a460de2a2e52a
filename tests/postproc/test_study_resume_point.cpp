// The restart an interrupted case resumes from, checked against its seal
// (postproc/study/resume_point.h): partial files removed, a damaged or unsealed newest
// restart set aside for the previous one.
#include "postproc/study/resume_point.h"

#include "temp_dir.h"
#include "test_files.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace fdem::study;

namespace {

void put(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  fdem::test::write_text(p, text);
}

// A restart file with its seal, as fix fdem/restart writes them (the SHA-256 by sha256sum).
void sealed(const fs::path& p, const std::string& text) {
  put(p, text);
  const std::string cmd = fmt::format("printf '# fdem restart seal\\nsize %s\\nsha256 %s\\nnprocs 1\\nprocgrid 1 1 1\\n' "
                                      "$(stat -c %s '{0}') $(sha256sum < '{0}' | cut -d' ' -f1) > '{0}.sum'",
                                      p.string());
  ASSERT_EQ(std::system(cmd.c_str()), 0);
}

// Files of a case folder: each sealed with the text `sealed_as` ("": never sealed), then
// holding `now` (the same text: intact; another: damaged).
struct CaseFile {
  std::string path, sealed_as, now;
};
void lay_out(const fs::path& c, const std::vector<CaseFile>& files) {
  for (const auto& f : files) {
    if (!f.sealed_as.empty()) sealed(c / f.path, f.sealed_as);
    put(c / f.path, f.now);
  }
}

}  // namespace

TEST(ResumePoint, AnIntactRestartIsResumedFromAndPartialFilesAreRemoved) {
  const fdem::test::TempDir tmp("resume_point");
  const fs::path c = tmp.path / "case";
  lay_out(c, {{"run/consolidated.restart", "0\n", "0\n"},
              {"run/shear.1200.restart", "20\n", "20\n"},
              {"run/shear.1230.restart.tmp", "", "partial"},
              {"resume2/shear.1300.restart.sum.tmp", "", "partial"}});
  const ResumePoint r = find_resume_point(c.string());
  EXPECT_EQ(r.restart, (c / "run" / "shear.1200.restart").string());
  EXPECT_EQ(r.removed.size(), 2u);
  EXPECT_FALSE(fs::exists(c / "run" / "shear.1230.restart.tmp"));
  EXPECT_FALSE(fs::exists(c / "resume2" / "shear.1300.restart.sum.tmp"));
  EXPECT_TRUE(r.rejected.empty());
  EXPECT_EQ(restart_problem((c / "run" / "shear.1200.restart").string()), "");
}

TEST(ResumePoint, DamagedAndUnsealedRestartsAreSetAsideForThePreviousOne) {
  const fdem::test::TempDir tmp("resume_point_bad");
  const fs::path c = tmp.path / "case";
  lay_out(c, {{"run/consolidated.restart", "0\n", "0\n"},
              {"run/shear.1100.restart", "10\n", "10\n"},
              {"run/shear.1150.restart", "15\n", "16\n"},                // same size, other bytes
              {"resume2/shear.1200.restart", "20\n", "20 and more\n"},   // longer than sealed
              {"resume2/shear.1250.restart", "", "25\n"}});                // no seal
  const fs::path r1250 = c / "resume2" / "shear.1250.restart", r1200 = c / "resume2" / "shear.1200.restart",
                 r1150 = c / "run" / "shear.1150.restart";
  const ResumePoint r = find_resume_point(c.string());
  EXPECT_EQ(r.restart, (c / "run" / "shear.1100.restart").string());
  ASSERT_EQ(r.rejected.size(), 3u);
  EXPECT_EQ(r.rejected[0].file, r1250.string());
  EXPECT_EQ(r.rejected[0].problem, "it has no seal " + r1250.string() + ".sum");
  EXPECT_EQ(r.rejected[1].problem, "it is 12 bytes, its seal records 3");
  EXPECT_EQ(r.rejected[2].problem, "its SHA-256 is not the one its seal records: its contents were changed");
  for (const fs::path& f : {r1250, r1200, r1150}) {
    EXPECT_FALSE(fs::exists(f)) << f;
    EXPECT_TRUE(fs::exists(f.string() + ".rejected")) << f;
  }
  EXPECT_TRUE(fs::exists(r1200.string() + ".sum.rejected"));
}

TEST(ResumePoint, NoRestartLeftMeansStartAgain) {
  const fdem::test::TempDir tmp("resume_point_none");
  const fs::path c = tmp.path / "case";
  put(c / "run" / "consolidated.restart", "0\n");  // no seal
  const ResumePoint r = find_resume_point(c.string());
  EXPECT_EQ(r.restart, "");
  ASSERT_EQ(r.rejected.size(), 1u);
}
