// The study's spectrum law and the spectrum-file reader.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/fourier_spectrum.h"

using namespace fdem;

namespace {
std::string write_temp(const std::string& text) {
  static int k = 0;
  const auto p = std::filesystem::temp_directory_path() /
                 ("fdem_spec_" + std::to_string(getpid()) + "_" + std::to_string(k++) + ".txt");
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}
std::string error_of(const std::string& text) {
  try {
    read_spectrum_file(write_temp(text));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Spectrum, StudyLaw) {
  SpectrumLaw law;
  law.d3 = 0.12;
  law.d2 = 0.03;
  law.tail = 0.01;
  const Spectrum s = spectrum_from_law(law);
  ASSERT_EQ(s.n_max(), 64);
  EXPECT_EQ(s.D[0], 1.0);
  EXPECT_EQ(s.D[1], 0.0);
  EXPECT_DOUBLE_EQ(s.D[2], 0.03);
  for (int n = 3; n <= 7; ++n) EXPECT_NEAR(s.D[n], std::pow(2.0, -2 * std::log2(n / 3.0) + std::log2(0.12)), 1e-15);
  EXPECT_DOUBLE_EQ(s.D[8], 0.01);
  EXPECT_DOUBLE_EQ(s.D[16], 0.01 / 4);
  law.d3 = -0.1;
  EXPECT_THROW(spectrum_from_law(law), std::invalid_argument);
}

TEST(Spectrum, FileRoundTrip) {
  const Spectrum s = read_spectrum_file(write_temp("# measured\n0 1\n3 0.1   # comment\n\n5 0.02\n"));
  EXPECT_DOUBLE_EQ(s.D[3], 0.1);
  EXPECT_DOUBLE_EQ(s.D[5], 0.02);
  EXPECT_EQ(s.D[4], 0.0);
}

TEST(Spectrum, MalformedFilesNameLineAndValue) {
  EXPECT_NE(error_of("3 0.1\n4 abc\n").find(":2:"), std::string::npos);
  EXPECT_NE(error_of("3 0.1 7\n").find(":1:"), std::string::npos);
  EXPECT_NE(error_of("99 0.1\n").find("n = 99"), std::string::npos);
  EXPECT_NE(error_of("3 -0.1\n").find("D_3"), std::string::npos);
  EXPECT_NE(error_of("0 2\n").find("D_0"), std::string::npos);
  EXPECT_NE(error_of("# nothing\n").find("no 'n D_n'"), std::string::npos);
  EXPECT_THROW(read_spectrum_file("/nonexistent/spectrum.txt"), std::runtime_error);
}

// A mode listed twice was silently the last value: now refused with both lines.
TEST(Spectrum, ModeGivenTwiceIsRefusedWithBothLines) {
  const std::string e = error_of("# law\n3 0.1\n4 0.05\n3 0.2\n");
  EXPECT_NE(e.find(":4: mode n = 3 given twice"), std::string::npos) << e;
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
  // Whole tokens only, CRLF accepted.
  EXPECT_NE(error_of("3.5 0.1\n").find(":1: mode '3.5'"), std::string::npos);
  EXPECT_NE(error_of("3 0.1x\n").find(":1: D_n '0.1x'"), std::string::npos);
  EXPECT_NE(error_of("3 nan\n").find("D_3 = nan"), std::string::npos);
  EXPECT_EQ(error_of("0 1\r\n3 0.1\r\n"), "");
}

// Issue 26 part 3, item 3: a NUL byte ended the line where it stood, so "3 0.1<NUL>9"
// gave D_3 = 0.1 without a word. Refused with file and line, in a comment too.
TEST(Spectrum, NulByteIsRefusedNamingFileAndLine) {
  const std::string path = write_temp(std::string("0 1\n3 0.1\0" "9\n5 0.02\n", 19));
  try {
    read_spectrum_file(path);
    FAIL() << "a NUL byte was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ":2: a NUL byte at column 6: not a text line");
  }
  EXPECT_NE(error_of(std::string("3 0.1 # \0\n", 10)).find(":1: a NUL byte at column 9"), std::string::npos);
}
