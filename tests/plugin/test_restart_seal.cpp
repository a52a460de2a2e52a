// The seal of a restart file (liggghts_plugin/restart_seal.h): SHA-256 against the
// standard's test vectors and coreutils' sha256sum, and every way a file can disagree
// with its seal named.
#include "liggghts_plugin/restart_seal.h"

#include "../core/temp_dir.h"
#include "../core/test_files.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace {

using fdem::test::write_text;

TEST(RestartSeal, Sha256OfTheStandardsVectors) {
  EXPECT_EQ(fdem::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(fdem::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(fdem::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(fdem::sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(RestartSeal, FileSumIsSha256sums) {
  const fdem::test::TempDir tmp("seal_sum");
  const fs::path d = tmp.path;
  std::string bytes;
  for (int k = 0; k < 3000000; ++k) bytes += static_cast<char>((k * 7919) & 0xff);
  write_text(d / "f.restart", bytes);
  std::uint64_t size = 0;
  const std::string mine = fdem::sha256_of_file((d / "f.restart").string(), &size);
  EXPECT_EQ(size, bytes.size());
  EXPECT_EQ(mine, fdem::sha256_hex(bytes));
  const std::string cmd = "sha256sum '" + (d / "f.restart").string() + "'";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[65] = {};
  ASSERT_EQ(std::fread(buf, 1, 64, p), 64u);
  pclose(p);
  EXPECT_EQ(mine, std::string(buf, 64));
}

TEST(RestartSeal, EveryDisagreementIsNamed) {
  const fdem::test::TempDir tmp("seal_problems");
  const fs::path d = tmp.path;
  const std::string f = (d / "shear.100.restart").string();
  write_text(f, std::string(5000, 'x') + "restart");
  EXPECT_NE(fdem::restart_seal_problem(f).find("has no seal " + f + ".sum"), std::string::npos);
  const fdem::RestartSeal seal = fdem::write_restart_seal(f, 2, {2, 1, 1});
  EXPECT_EQ(seal.size, 5007u);
  EXPECT_FALSE(fs::exists(f + ".sum.tmp"));
  fdem::RestartSeal read;
  EXPECT_EQ(fdem::restart_seal_problem(f, &read), "");
  EXPECT_EQ(read.sha256, seal.sha256);
  EXPECT_EQ(read.nprocs, 2);
  EXPECT_EQ(read.procgrid[0], 2);

  const std::string whole = std::string(5000, 'x') + "restart";
  write_text(f, "");
  EXPECT_NE(fdem::restart_seal_problem(f).find("is 0 bytes, its seal " + f + ".sum records 5007: the file is empty"),
            std::string::npos) << fdem::restart_seal_problem(f);
  write_text(f, whole.substr(0, 1000));
  EXPECT_NE(fdem::restart_seal_problem(f).find("is 1000 bytes, its seal " + f + ".sum records 5007: the file is truncated"),
            std::string::npos);
  write_text(f, whole + "more");
  EXPECT_NE(fdem::restart_seal_problem(f).find("longer than written"), std::string::npos);
  std::string changed = whole;
  changed[2500] = 'y';
  write_text(f, changed);
  EXPECT_NE(fdem::restart_seal_problem(f).find("its contents were changed or damaged"), std::string::npos);
  write_text(f, whole);
  EXPECT_EQ(fdem::restart_seal_problem(f), "");

  write_text(f + ".sum", "size 5007\nsha256 xyz\n");
  EXPECT_NE(fdem::restart_seal_problem(f).find("line 2 is not a seal line: 'sha256 xyz'"), std::string::npos);
  write_text(f + ".sum", "size 5007\n");
  EXPECT_NE(fdem::restart_seal_problem(f).find("records no 'sha256'"), std::string::npos);
}

// A seal is written whole by write_restart_seal: a changed one is refused, line by line,
// before its processor grid reaches a `processors` command.
TEST(RestartSeal, AnEditedSealIsRefused) {
  const fdem::test::TempDir tmp("seal_edited");
  const fs::path d = tmp.path;
  const std::string f = (d / "shear.100.restart").string();
  write_text(f, std::string(300, 'x'));
  fdem::write_restart_seal(f, 2, {1, 2, 1});
  const std::string good = fdem::test::slurp(f + ".sum");
  ASSERT_EQ(fdem::restart_seal_problem(f), "");
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    write_text(f + ".sum", s.replace(at, from.size(), to));
    return fdem::restart_seal_problem(f);
  };
  const auto refused = [](const std::string& problem, const std::string& why) {
    return problem.find(why) != std::string::npos ? ::testing::AssertionSuccess()
                                                  : ::testing::AssertionFailure() << problem;
  };
  EXPECT_TRUE(refused(with("procgrid 1 2 1", "procgrid -1 -2 1"), "line 5 is not a seal line: 'procgrid -1 -2 1'"));
  EXPECT_TRUE(refused(with("procgrid 1 2 1", "procgrid 1 2"), "not a seal line"));
  EXPECT_TRUE(refused(with("procgrid 1 2 1", "procgrid 1 1 1"), "processor grid 1 by 1 by 1 that is not its 2 ranks"));
  EXPECT_TRUE(refused(with("nprocs 2", "nprocs +2"), "line 4 is not a seal line"));
  EXPECT_TRUE(refused(with("size 300", "size -300"), "line 2 is not a seal line: 'size -300'"));
  EXPECT_TRUE(refused(with("size 300", "size 300x"), "not a seal line"));
  EXPECT_TRUE(refused(with("size 300", "size 300\nsize 300"), "line 3 gives 'size' a second time"));
  EXPECT_TRUE(refused(with("nprocs 2\n", ""), "records no 'nprocs'"));
  EXPECT_TRUE(refused(with("procgrid 1 2 1\n", ""), "records no 'procgrid'"));
  EXPECT_EQ(with("nprocs 2", "nprocs 2"), "");
  EXPECT_NE(fdem::restart_seal_problem((d / "none.restart").string()).find("does not exist"), std::string::npos);
}

}  // namespace
