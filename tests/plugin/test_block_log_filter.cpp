// What a diverted block of LIGGGHTS output still passes to the main log
// (liggghts_plugin/block_log_filter.h, diverted_stream.h; fdem/run_blocks).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "liggghts_plugin/block_log_filter.h"
#include "liggghts_plugin/diverted_stream.h"

namespace {

using fdem::BlockLogFilter;

const char* kBlock =
    "Setting up run at Thu Dec 24 02:33:24 2026\n"
    "\n"
    "Memory usage per processor = 7.55 Mbytes\n"
    "    Step            sxx            syy        s_error\n"
    "       0              0              0              1\n"
    "    1000      1.4836991      17.520166     0.99999828\n"
    "WARNING: Time step 1e-05 exceeds the critical step\n"
    "    2000      49.851179     -5.2896652     9.9e-01\n"
    "Loop time of 0.125754 on 1 procs for 2000 steps with 2417 atoms\n";

TEST(BlockLogFilter, KeepsTheLastThermoRowAndPassesOnWarningsErrorsAndMessages) {
  BlockLogFilter f;
  std::vector<std::string> passed;
  // Written in pieces that split lines, as fprintf through a buffer does.
  const std::string text = std::string(kBlock) + "fdem: a message\nERROR: it broke (x.cpp:1)\n";
  for (std::size_t i = 0; i < text.size(); i += 7)
    for (std::string& line : f.feed(std::string_view(text).substr(i, 7))) passed.push_back(line);
  EXPECT_EQ(f.thermo_header(), "    Step            sxx            syy        s_error");
  EXPECT_EQ(f.last_thermo_row(), "    2000      49.851179     -5.2896652     9.9e-01");
  ASSERT_EQ(passed.size(), 3u);
  EXPECT_EQ(passed[0], "WARNING: Time step 1e-05 exceeds the critical step\n");
  EXPECT_EQ(passed[1], "fdem: a message\n");
  EXPECT_EQ(passed[2], "ERROR: it broke (x.cpp:1)\n");
}

TEST(BlockLogFilter, ARepeatedWarningPassesOnceAndALineWithoutItsNewlineWaits) {
  BlockLogFilter f;
  EXPECT_EQ(f.feed("WARNING: again\nWARNING: again\nWARNING: other\n").size(), 2u);
  EXPECT_TRUE(f.feed("ERROR: not yet ended").empty());
  EXPECT_EQ(f.feed("\n").size(), 1u);
}

TEST(BlockLogFilter, ARowOfAnotherWidthOrWithWordsIsNotAThermoRow) {
  BlockLogFilter f;
  f.feed("Step a b\n1 2 3\n");
  f.feed("Loop time of 1 on 1 procs\n4 5\nNlocal: 7 ave\n");
  EXPECT_EQ(f.last_thermo_row(), "1 2 3");
  EXPECT_TRUE(fdem::must_reach_main_log("ERROR on proc 1: lost atoms"));
  EXPECT_FALSE(fdem::must_reach_main_log(" ERROR indented is LIGGGHTS's echo of a command"));
}

TEST(DivertedStream, TheSideFileGetsEverythingTheOriginalOnlyWhatMustReachIt) {
  std::FILE* original = std::tmpfile();
  std::FILE* side = std::tmpfile();
  ASSERT_TRUE(original && side);
  {
    fdem::DivertedStream d(original, side);
    std::fprintf(d.stream(), "%s", kBlock);
    std::fprintf(d.stream(), "ERROR: %s (%s:%d)\n", "bad", "f.cpp", 3);
    EXPECT_EQ(d.filter().last_thermo_row(), "    2000      49.851179     -5.2896652     9.9e-01");
  }
  const auto read_all = [](std::FILE* f) {
    std::rewind(f);
    std::string s;
    for (int c; (c = std::fgetc(f)) != EOF;) s.push_back(static_cast<char>(c));
    return s;
  };
  EXPECT_EQ(read_all(side), std::string(kBlock) + "ERROR: bad (f.cpp:3)\n");
  EXPECT_EQ(read_all(original), "WARNING: Time step 1e-05 exceeds the critical step\nERROR: bad (f.cpp:3)\n");
  std::fclose(original);
  std::fclose(side);
}

}  // namespace
