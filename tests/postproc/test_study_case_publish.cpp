// A finished case to the committed results and back (postproc/study/case_publish.h), and
// the error a failed solver stopped with (solver_log.h, first_solver_error).
#include "postproc/study/case_publish.h"
#include "postproc/study/solver_log.h"

#include "temp_dir.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace fdem::study;
using fdem::test::slurp;

namespace {

void put(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  fdem::test::write_text(p, text);
}

// A finished case folder as the runner leaves it (with `cycles`: a cyclic loading's).
fs::path finished_case(const fs::path& study, const std::string& name, bool cycles = false) {
  const fs::path c = study / name;
  for (const char* f : {"run/shear.csv", "run/consolidation.csv", "case.json", "packing/packing.json", "DONE",
                        "attempts.log", "run/shear.1200.restart", "packing/grains.csv"})
    put(c / f, std::string(f) + " of " + name + "\n");
  if (cycles) put(c / "run" / "cycles.csv", "cycle\n1\n");
  return c;
}

}  // namespace

TEST(CasePublish, TheSmallFilesReplaceThePublishedCaseWhole) {
  const fdem::test::TempDir tmp("publish");
  const fs::path results = tmp.path / "results";
  put(results / "a" / "stale.csv", "from an earlier run\n");
  publish_case(finished_case(tmp.path / "study", "a").string(), (results / "a").string());
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(results / "a")) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"DONE", "attempts.log", "case.json", "consolidation.csv", "packing.json",
                                             "shear.csv"}));
  EXPECT_EQ(slurp(results / "a" / "shear.csv"), "run/shear.csv of a\n");
  EXPECT_FALSE(fs::exists(results / ".a.partial"));
  publish_case(finished_case(tmp.path / "study", "b", true).string(), (results / "b").string());
  EXPECT_EQ(slurp(results / "b" / "cycles.csv"), "cycle\n1\n");
}

TEST(CasePublish, AMissingFileLeavesThePublishedCaseAsItWas) {
  const fdem::test::TempDir tmp("publish_missing");
  const fs::path c = finished_case(tmp.path / "study", "a"), results = tmp.path / "results";
  put(results / "a" / "shear.csv", "committed\n");
  fs::remove(c / "attempts.log");
  try {
    publish_case(c.string(), (results / "a").string());
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((c / "attempts.log").string() + ": no such file"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(slurp(results / "a" / "shear.csv"), "committed\n");
  EXPECT_FALSE(fs::exists(results / ".a.partial"));
}

TEST(CasePublish, ACommittedCaseGoesBackInTheLayoutOfAStudysCase) {
  const fdem::test::TempDir tmp("copy_committed");
  const fs::path results = tmp.path / "results";
  publish_case(finished_case(tmp.path / "study", "a", true).string(), (results / "a").string());
  put(results / "a" / "consolidated_micro.csv", "psi6_local,psi6_global\n0.6,0.2\n");
  const fs::path into = tmp.path / "other" / ".a.restoring";
  copy_committed_case((results / "a").string(), into.string());
  for (const char* f : {"case.json", "DONE", "attempts.log", "consolidated_micro.csv", "run/shear.csv",
                        "run/consolidation.csv", "run/cycles.csv"})
    EXPECT_TRUE(fs::exists(into / f)) << f;
  EXPECT_EQ(slurp(into / "DONE"), "DONE of a\n");
  // A case published before DONE was: one saying where it came from.
  fs::remove(results / "a" / "DONE");
  fs::remove_all(into);
  copy_committed_case((results / "a").string(), into.string());
  EXPECT_EQ(slurp(into / "DONE"), "restored from " + (results / "a").string() + "\n");
}

TEST(SolverLog, TheFirstErrorWithItsIndentedLinesFromTheFirstFileThatHasOne) {
  const fdem::test::TempDir tmp("solver_error");
  const fs::path log = tmp.path / "log", screen = tmp.path / "screen", mpirun = tmp.path / "mpirun";
  put(log, "fdem: settings checked\nTotal wall time: 0:00:00\n");
  put(screen, "x\nERROR: fdem/check_settings:\n  setting kn = '-1': out of range\n\tsecond\nTotal wall time\n"
              "ERROR: another\n");
  put(mpirun, "ERROR on proc 1: Lost atoms\n");
  EXPECT_EQ(first_solver_error({log.string(), screen.string(), mpirun.string()}),
            (std::vector<std::string>{"ERROR: fdem/check_settings:", "  setting kn = '-1': out of range", "\tsecond"}));
  EXPECT_EQ(first_solver_error({(tmp.path / "none").string(), mpirun.string()}),
            (std::vector<std::string>{"ERROR on proc 1: Lost atoms"}));
  EXPECT_TRUE(first_solver_error({log.string()}).empty());
}
