// The packing folder as an output (docs/reliability.md): --force replaces only a packing
// folder; SIGTERM / SIGINT during pack leave no temporary folder; stale temporary
// folders of killed runs are reported and removed by the next run.
#include "fourier_gen/interrupt.h"
#include "fourier_gen/packing_writer.h"
#include "packing_fixture.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include <fmt/format.h>

namespace fdem {
namespace {

namespace fs = std::filesystem;
using test::slurp;
using test::TempDir;

int run(const std::string& args, std::string& out, const TempDir& t) {
  return fdem::test::run_fourier_gen(args, out, t, 120);
}

// Entries of the folder whose names start with `prefix`.
std::vector<std::string> starting_with(const TempDir& t, const std::string& prefix) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(t.path))
    if (e.path().filename().string().rfind(prefix, 0) == 0) v.push_back(e.path().filename().string());
  return v;
}

// A pid that was just used and is no longer running.
pid_t dead_pid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  waitpid(pid, nullptr, 0);
  return pid;
}

}  // namespace

// Item 4: `pack --force` deleted a user's folder with unrelated files in it.
TEST(PackForce, ReplacesOnlyAPackingFolderHoldingNothingElse) {
  TempDir t("force");
  std::string out;
  fs::create_directory(t / "thesis");
  std::ofstream(t / "thesis/chapter1.tex") << "years of work\n";
  EXPECT_NE(run("pack --n 20 --d3 0.12 --force --out " + (t / "thesis"), out, t), 0);
  EXPECT_NE(out.find(t / "thesis"), std::string::npos) << out;
  EXPECT_NE(out.find("not a packing folder"), std::string::npos) << out;
  EXPECT_EQ(slurp(t / "thesis/chapter1.tex"), "years of work\n");

  // A folder with a packing.json of another format is not a packing folder either.
  fs::create_directory(t / "other");
  std::ofstream(t / "other/packing.json") << R"({"format": "something_else"})";
  EXPECT_NE(run("pack --n 20 --d3 0.12 --force --out " + (t / "other"), out, t), 0);
  EXPECT_NE(out.find("fdem_packing"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(t / "other/packing.json"));

  // A regular file is not replaced by a folder.
  std::ofstream(t / "file") << "data\n";
  EXPECT_NE(run("pack --n 20 --d3 0.12 --force --out " + (t / "file"), out, t), 0);
  EXPECT_NE(out.find(t / "file"), std::string::npos) << out;
  EXPECT_EQ(slurp(t / "file"), "data\n");

  // A real packing folder: refused without --force, replaced with it...
  ASSERT_EQ(run("pack --n 20 --d3 0.12 --seed 1 --out " + (t / "p"), out, t), 0) << out;
  EXPECT_NE(run("pack --n 20 --d3 0.12 --seed 2 --out " + (t / "p"), out, t), 0);
  EXPECT_NE(out.find("exists already"), std::string::npos) << out;
  const std::string first = slurp(t / "p/grains.csv");
  ASSERT_EQ(run("pack --n 20 --d3 0.12 --seed 2 --force --out " + (t / "p"), out, t), 0) << out;
  EXPECT_NE(slurp(t / "p/grains.csv"), first);
  // ... but not once the user has put a file of their own in it.
  std::ofstream(t / "p/notes.txt") << "mine\n";
  EXPECT_NE(run("pack --n 20 --d3 0.12 --seed 3 --force --out " + (t / "p"), out, t), 0);
  EXPECT_NE(out.find("notes.txt"), std::string::npos) << out;
  EXPECT_EQ(slurp(t / "p/notes.txt"), "mine\n");
  EXPECT_TRUE(starting_with(t, ".p.").empty());
}

// Item 10: SIGTERM or SIGINT while the folder is being written left .DIR.tmpPID
// folders (up to 40 MB) behind. Now the temporary folder is removed, nothing is left
// at DIR, and the process still ends by the signal.
class PackSignal : public ::testing::TestWithParam<int> {};

TEST_P(PackSignal, LeavesNoTemporaryFolder) {
  const int sig = GetParam();
  TempDir t("signal");
  const std::string log = t / "pack.log";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    const std::string out = t / "p";
    execl(FOURIER_GEN_EXE, FOURIER_GEN_EXE, "pack", "--n", "600", "--d3", "0.12", "--seed", "4", "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Signal as soon as the temporary folder exists: the files are being written.
  bool seen = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!seen && std::chrono::steady_clock::now() < deadline) {
    seen = !starting_with(t, ".p.tmp").empty();
    if (!seen) {
      if (waitpid(pid, nullptr, WNOHANG) == pid) FAIL() << "pack ended before writing: " << slurp(log);
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
  ASSERT_TRUE(seen) << "no temporary folder appeared";
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string out = slurp(log);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    // The signal came after the last file: the run is complete, which is also fine.
    EXPECT_TRUE(fs::exists(t / "p/packing.json")) << out;
  } else {
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "status " << status << "\n" << out;
    EXPECT_NE(out.find("interrupted by " + signal_name(sig)), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(t / "p"));
  }
  EXPECT_TRUE(starting_with(t, ".p.").empty()) << starting_with(t, ".p.").front();
}

INSTANTIATE_TEST_SUITE_P(TermAndInt, PackSignal, ::testing::Values(SIGTERM, SIGINT),
                         [](const ::testing::TestParamInfo<int>& i) { return signal_name(i.param).substr(3); });

// The same in the library: an interruption request stops generation and writing, and
// the writer removes its temporary folder.
TEST(PackInterrupt, RequestStopsGenerationAndWritingWithoutLeftovers) {
  TempDir t("interrupt");
  PackedSample s = generate_packing(test::small_pack(40, 0.12, 1));
  cluster_packing(s, OdecParams{}, 1.0);
  request_interrupt(SIGTERM);
  EXPECT_THROW(generate_packing(test::small_pack(40, 0.12, 1)), Interrupted);
  try {
    write_packing_folder(s, {{"seed", 1}}, t / "p", false);
    ADD_FAILURE() << "no Interrupted";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal, SIGTERM);
  }
  request_interrupt(0);
  EXPECT_FALSE(fs::exists(t / "p"));
  EXPECT_TRUE(starting_with(t, ".p.").empty());
  write_packing_folder(s, {{"seed", 1}}, t / "p", false);
  EXPECT_TRUE(fs::exists(t / "p/packing.json"));
}

// Item 10: a SIGKILLed pack leaves .DIR.tmpPID behind; the next pack of DIR says so and
// removes it when its process is gone, and leaves alone what it must not touch.
TEST(PackStale, NextRunReportsAndRemovesDeadTemporaryFolders) {
  TempDir t("stale");
  std::string out;
  const pid_t dead = dead_pid(), dead2 = dead_pid();
  const std::string stale = t / fmt::format(".p.tmp{}", dead);
  fs::create_directory(stale);
  std::ofstream(stale + "/grains.csv") << "id,x,y\n";
  std::ofstream(stale + fmt::format("/contours.csv.tmp{}", dead)) << "id,x";
  const std::string alive = t / fmt::format(".p.tmp{}", getpid());  // this test is running
  fs::create_directory(alive);
  const std::string foreign = t / fmt::format(".p.tmp{}", dead2);
  fs::create_directory(foreign);
  std::ofstream(foreign + "/thesis.tex") << "mine\n";
  ASSERT_EQ(run("pack --n 20 --d3 0.12 --out " + (t / "p"), out, t), 0) << out;
  EXPECT_NE(out.find(stale + ": removed the stale temporary folder"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_NE(out.find(alive + ": left alone"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(foreign + "/thesis.tex"));
  EXPECT_NE(out.find(foreign + ": left alone"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(t / "p/packing.json"));
}

}  // namespace fdem
