// The atomic writer (core/atomic_file.h): outputs replace only regular files, never a
// FIFO, a device, a folder or what a link points to unless that is a regular file; a
// missing folder is named; a set of files is written all or nothing. Every test works
// in its own temporary folder (never on the machine's /dev).
#include "core/atomic_file.h"

#include "error_of.h"
#include "temp_dir.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

using namespace fdem;
using fdem::test::error_of;
using fdem::test::slurp;
using Dir = fdem::test::TempDir;
namespace fs = std::filesystem;

namespace {

bool is_fifo(const std::string& p) {
  struct stat st {};
  return lstat(p.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

// Nothing but the named entries in the folder (no temporaries left behind).
std::vector<std::string> entries(const Dir& d) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(d.path)) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

// The writer under test, given the whole text.
void write_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(path, [&](std::ostream& o) { o << text; });
}

}  // namespace

TEST(AtomicFile, RefusesAFifoAndASymlinkToOneAndLeavesThemAsTheyWere) {
  Dir d("fifo");
  ASSERT_EQ(mkfifo((d / "fifo").c_str(), 0644), 0);
  fs::create_symlink(d / "fifo", d / "link");
  for (const char* name : {"fifo", "link"}) {
    const std::string e = error_of([&] { write_atomically(d / name, "x,y\n"); });
    EXPECT_NE(e.find(d / name), std::string::npos) << e;
    EXPECT_NE(e.find("FIFO"), std::string::npos) << e;
    EXPECT_NE(e.find("refusing"), std::string::npos) << e;
  }
  EXPECT_TRUE(is_fifo(d / "fifo"));
  EXPECT_TRUE(fs::is_symlink(d / "link"));
  EXPECT_EQ(entries(d), (std::vector<std::string>{"fifo", "link"}));
  // The same for the writers that need a file name (VTK, gnuplot).
  bool called = false;
  EXPECT_THROW(write_file_atomically_via(d / "link", [&](const std::string&) { called = true; }), std::runtime_error);
  EXPECT_FALSE(called);
}

TEST(AtomicFile, RefusesFoldersDanglingLinksAndMissingParents) {
  Dir d("kinds");
  fs::create_directory(d / "sub");
  fs::create_symlink(d / "nowhere", d / "dangling");
  EXPECT_NE(error_of([&] { write_atomically(d / "sub", "1"); }).find("is a folder"), std::string::npos);
  EXPECT_NE(error_of([&] { write_atomically(d / "dangling", "1"); }).find("dangling"), std::string::npos);
  const std::string e = error_of([&] { write_atomically(d / "missing/out.csv", "1"); });
  EXPECT_NE(e.find(d / "missing" + ": folder does not exist"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(d / "missing"));
  EXPECT_TRUE(fs::is_directory(d / "sub"));
  EXPECT_TRUE(fs::is_symlink(d / "dangling"));
}

TEST(AtomicFile, ReplacesARegularFileAndWritesThroughALinkToOne) {
  Dir d("regular");
  write_atomically(d / "a.csv", "old\n");
  write_atomically(d / "a.csv", "new\n");
  EXPECT_EQ(slurp(d / "a.csv"), "new\n");
  fs::create_symlink(d / "a.csv", d / "link.csv");
  write_atomically(d / "link.csv", "through\n");
  EXPECT_TRUE(fs::is_symlink(d / "link.csv"));  // the link is kept, its file replaced
  EXPECT_EQ(slurp(d / "a.csv"), "through\n");
  EXPECT_EQ(entries(d), (std::vector<std::string>{"a.csv", "link.csv"}));
}

TEST(AtomicFile, FailedWriteLeavesNoFile) {
  Dir d("fail");
  EXPECT_THROW(write_file_atomically(d / "x.csv", [](std::ostream&) { throw std::runtime_error("boom"); }),
               std::runtime_error);
  EXPECT_TRUE(entries(d).empty());
}

TEST(AtomicFileSet, WritesAllOrNothing) {
  Dir d("set");
  write_atomically(d / "b.csv", "previous\n");
  ASSERT_EQ(mkfifo((d / "c.csv").c_str(), 0644), 0);
  AtomicFileSet bad;
  bad.add(d / "a.csv", "a\n");
  bad.add(d / "b.csv", "b\n");
  bad.add(d / "c.csv", "c\n");  // a FIFO: the whole set is refused
  const std::string e = error_of([&] { bad.commit(); });
  EXPECT_NE(e.find(d / "c.csv"), std::string::npos) << e;
  EXPECT_EQ(entries(d), (std::vector<std::string>{"b.csv", "c.csv"}));
  EXPECT_EQ(slurp(d / "b.csv"), "previous\n");
  EXPECT_TRUE(is_fifo(d / "c.csv"));

  AtomicFileSet good;
  good.add(d / "a.csv", "a\n");
  good.add(d / "b.csv", "b\n");
  EXPECT_THROW(good.add(d / "a.csv", "again"), std::logic_error);
  good.commit();
  EXPECT_EQ(slurp(d / "a.csv"), "a\n");
  EXPECT_EQ(slurp(d / "b.csv"), "b\n");
  EXPECT_EQ(entries(d), (std::vector<std::string>{"a.csv", "b.csv", "c.csv"}));
}
