// fdem_reduce as a command (docs/fdem_reduce.md, docs/reliability.md): refuses NaN rows
// naming file:line, never skips a missing dump, errors on a requested step that is not
// there, and writes its outputs all or nothing (no partial rose.*.csv after an error).
#include "core/micro_dump.h"
#include "temp_dir.h"  // tests/core
#include "test_files.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <utility>
#include <vector>

#include <fmt/format.h>

using namespace fdem;
namespace fs = std::filesystem;
using fdem::test::slurp;

namespace {

// A test folder with the dumps/ subfolder fdem_reduce reads.
struct Dir : fdem::test::TempDir {
  explicit Dir(const std::string& tag) : TempDir("reduce_cli_" + tag) { fs::create_directories(path / "dumps"); }
};

int reduce(const std::string& args, std::string& out, const Dir& d) {
  const std::string log = d / "reduce.log";
  const int rc = std::system(fmt::format("timeout 60 {} {} > {} 2>&1", FDEM_REDUCE_EXE, args, log).c_str());
  out = slurp(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Ten bodies on a ring, each touching the next, at `step` (body_p < body_q, docs/formats.md).
void write_step(const Dir& d, std::int64_t step) {
  const CellHeader cell{step, 0.3, 0.3, 1.0};
  ContactDump contacts{cell, {}};
  GrainDump grains{cell, {}};
  for (int i = 0; i < 10; ++i) {
    const double a = 2 * M_PI * i / 10;
    grains.grains.push_back({i + 1, 0.15 + 0.05 * std::cos(a), 0.15 + 0.05 * std::sin(a), 0.0, 1e-4 * i * step});
    Contact c;
    c.body_p = i + 1;
    c.body_q = (i + 1) % 10 + 1;
    c.sphere_p = 10 * i;
    c.sphere_q = 10 * ((i + 1) % 10);
    const double b = a + M_PI / 10 + M_PI / 2;
    c.normal = {std::cos(b), std::sin(b)};
    c.force = (100.0 + i + step) * c.normal;
    c.branch = 0.031 * c.normal;
    c.contact_point = 0.0155 * c.normal;
    if (c.body_p > c.body_q) {  // 10 -> 1 closes the ring: written 1 -> 10, from body 1
      std::swap(c.body_p, c.body_q);
      std::swap(c.sphere_p, c.sphere_q);
      c.normal = -c.normal;
      c.force = -c.force;
      c.contact_point -= c.branch;
      c.branch = -c.branch;
    }
    contacts.contacts.push_back(c);
  }
  write_contact_dump(d / ("dumps/" + contact_dump_name(step)), contacts);
  write_grain_dump(d / ("dumps/" + grain_dump_name(step)), grains);
}

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> v;
  if (!fs::exists(dir)) return v;
  for (const auto& e : fs::directory_iterator(dir)) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST(ReduceCli, ReducesEveryStep) {
  Dir d("ok");
  for (int s : {100, 200, 300}) write_step(d, s);
  std::string out;
  ASSERT_EQ(reduce(d / "dumps" + " -o " + d / "red --per-grain", out, d), 0) << out;
  EXPECT_EQ(files_in(d / "red"), (std::vector<std::string>{"grains_micro.100.csv", "grains_micro.200.csv",
                                                           "grains_micro.300.csv", "micro.csv", "rose.100.csv",
                                                           "rose.200.csv", "rose.300.csv"}));
  const std::string micro = slurp(d / "red/micro.csv");
  EXPECT_EQ(std::count(micro.begin(), micro.end(), '\n'), 4);
  EXPECT_EQ(micro.find("nan"), std::string::npos) << micro;
  // --step picks steps.
  ASSERT_EQ(reduce(d / "dumps" + " -o " + d / "one --step 200", out, d), 0) << out;
  EXPECT_EQ(files_in(d / "one"), (std::vector<std::string>{"micro.csv", "rose.200.csv"}));
}

// A NaN row made micro.csv hold "nan" with exit 0, after rose.100/200.csv were written.
TEST(ReduceCli, NanRowIsRefusedWithFileAndLineAndNothingIsWritten) {
  Dir d("nan");
  for (int s : {100, 200, 300}) write_step(d, s);
  const std::string bad = d / ("dumps/" + contact_dump_name(300));
  std::string text = slurp(bad);
  const std::size_t row5 = [&] {  // start of line 5 (the third contact)
    std::size_t at = 0;
    for (int k = 0; k < 4; ++k) at = text.find('\n', at) + 1;
    return at;
  }();
  const std::size_t fx = [&] {  // the 7th field of that line
    std::size_t at = row5;
    for (int k = 0; k < 6; ++k) at = text.find(',', at) + 1;
    return at;
  }();
  text.replace(fx, text.find(',', fx) - fx, "nan");
  std::ofstream(bad, std::ios::binary) << text;
  std::string out;
  EXPECT_EQ(reduce(d / "dumps" + " -o " + d / "red", out, d), 1) << out;
  EXPECT_NE(out.find(bad + ":5: column 'fx': 'nan' is not a finite number"), std::string::npos) << out;
  EXPECT_TRUE(files_in(d / "red").empty()) << "partial outputs: " << files_in(d / "red").front();
  // Earlier outputs in OUT_DIR are left as they were.
  fs::create_directories(d / "red");
  std::ofstream(d / "red/micro.csv") << "previous\n";
  std::ofstream(d / "red/rose.100.csv") << "previous\n";
  EXPECT_EQ(reduce(d / "dumps" + " -o " + d / "red", out, d), 1) << out;
  EXPECT_EQ(slurp(d / "red/micro.csv"), "previous\n");
  EXPECT_EQ(slurp(d / "red/rose.100.csv"), "previous\n");
  EXPECT_EQ(files_in(d / "red"), (std::vector<std::string>{"micro.csv", "rose.100.csv"}));
}

// A step with one of its two files was skipped silently; a requested step that was not
// dumped was not even expressible.
TEST(ReduceCli, MissingDumpOrStepIsAnErrorNamingTheFile) {
  Dir d("missing");
  for (int s : {100, 200, 300}) write_step(d, s);
  std::string out;
  EXPECT_NE(reduce(d / "dumps" + " -o " + d / "red --step 400", out, d), 0);
  EXPECT_NE(out.find(d / ("dumps/" + contact_dump_name(400))), std::string::npos) << out;
  EXPECT_NE(out.find("step 400 was requested"), std::string::npos) << out;
  fs::remove(d / ("dumps/" + grain_dump_name(200)));
  EXPECT_EQ(reduce(d / "dumps" + " -o " + d / "red", out, d), 1);
  EXPECT_NE(out.find(d / ("dumps/" + contact_dump_name(200)) + ": no " + grain_dump_name(200)), std::string::npos) << out;
  EXPECT_TRUE(files_in(d / "red").empty());
  fs::remove(d / ("dumps/" + contact_dump_name(200)));
  fs::remove(d / ("dumps/" + contact_dump_name(300)));
  EXPECT_EQ(reduce(d / "dumps" + " -o " + d / "red", out, d), 1);
  EXPECT_NE(out.find(d / ("dumps/" + grain_dump_name(300)) + ": no " + contact_dump_name(300)), std::string::npos) << out;
  EXPECT_NE(reduce(d / "nowhere -o " + d / "red", out, d), 0);
  EXPECT_NE(out.find(d / "nowhere"), std::string::npos) << out;
}

// Every message names a file (and a line where there is one).
TEST(ReduceCli, MessagesNameFileAndLine) {
  Dir d("messages");
  write_step(d, 100);
  std::string out;
  // Headers that disagree: both files, line 1.
  GrainDump g = read_grain_dump(d / ("dumps/" + grain_dump_name(100)));
  g.cell.lx = 0.31;
  write_grain_dump(d / ("dumps/" + grain_dump_name(100)), g);
  EXPECT_EQ(reduce(d / "dumps" + " -o " + d / "red", out, d), 1);
  EXPECT_NE(out.find(d / ("dumps/" + contact_dump_name(100)) + ":1:"), std::string::npos) << out;
  EXPECT_NE(out.find(d / ("dumps/" + grain_dump_name(100)) + ":1"), std::string::npos) << out;
  // A contact naming a body that is not in grains.S.csv: its line.
  g.cell.lx = 0.3;
  g.grains.pop_back();
  write_grain_dump(d / ("dumps/" + grain_dump_name(100)), g);
  EXPECT_EQ(reduce(d / "dumps" + " -o " + d / "red", out, d), 1);
  EXPECT_NE(out.find(d / ("dumps/" + contact_dump_name(100)) + ":11: body 10 is not in"), std::string::npos) << out;
  // A repeated body id: both lines.
  g.grains.push_back(g.grains.front());
  write_grain_dump(d / ("dumps/" + grain_dump_name(100)), g);
  EXPECT_EQ(reduce(d / "dumps" + " -o " + d / "red", out, d), 1);
  EXPECT_NE(out.find(d / ("dumps/" + grain_dump_name(100)) + ":12: body id 1 repeats line 3"), std::string::npos) << out;
  EXPECT_TRUE(files_in(d / "red").empty());
}

// Outputs go through the atomic writer: a FIFO in OUT_DIR is refused, nothing written.
TEST(ReduceCli, FifoOutputIsRefusedAndNothingIsWritten) {
  Dir d("fifo");
  for (int s : {100, 200}) write_step(d, s);
  fs::create_directories(d / "red");
  ASSERT_EQ(mkfifo((d / "red/micro.csv").c_str(), 0644), 0);
  std::string out;
  EXPECT_EQ(reduce(d / "dumps" + " -o " + d / "red", out, d), 1);
  EXPECT_NE(out.find(d / "red/micro.csv"), std::string::npos) << out;
  EXPECT_EQ(files_in(d / "red"), (std::vector<std::string>{"micro.csv"}));
  struct stat st {};
  EXPECT_TRUE(lstat((d / "red/micro.csv").c_str(), &st) == 0 && S_ISFIFO(st.st_mode));
}

// Finite values that overflow in the reduction (forces near 1e308) used to give inf in
// micro.csv with exit 0; refused like a non-finite input, and nothing is written.
TEST(ReduceCli, OverflowingValuesAreRefusedAndNothingIsWritten) {
  Dir d("overflow");
  for (int s : {100, 200}) write_step(d, s);
  const std::string bad = d / ("dumps/" + contact_dump_name(200));
  std::string text = slurp(bad);
  std::size_t at = 0;  // the 7th field (fx) of every contact line gets 1e308
  std::string out_text;
  for (std::size_t line = 0; at < text.size(); ++line) {
    const std::size_t end = text.find('\n', at);
    std::string row = text.substr(at, end - at);
    if (line > 1 && !row.empty() && row[0] != '#') {  // after the two header lines
      std::size_t fx = 0;
      for (int k = 0; k < 6; ++k) fx = row.find(',', fx) + 1;
      row.replace(fx, row.find(',', fx) - fx, "1e308");
    }
    out_text += row + "\n";
    at = end + 1;
  }
  std::ofstream(bad, std::ios::binary) << out_text;
  std::string out;
  EXPECT_EQ(reduce(d / "dumps" + " -o " + d / "red", out, d), 1) << out;
  EXPECT_NE(out.find("step 200:"), std::string::npos) << out;
  EXPECT_NE(out.find("overflows"), std::string::npos) << out;
  EXPECT_TRUE(files_in(d / "red").empty());
}

// Issue 26 part 3, item 9: a grain at x = 50 in a 0.3 m cell was reduced. fix fdem/dump
// wraps every centre into the cell [0, lx) x [0, ly); one outside is a dump of another
// cell, refused naming file, line and value.
TEST(ReduceCli, BodyOutsideTheCellIsRefusedNamingFileLineAndValue) {
  Dir d("outside");
  write_step(d, 100);
  const std::string path = d / ("dumps/" + grain_dump_name(100));
  const GrainDump good = read_grain_dump(path);
  std::string out;
  for (const auto& [move, says] : std::vector<std::pair<std::function<void(GrainRecord&)>, std::string>>{
           {[](GrainRecord& g) { g.x = 50; }, ":6: body 4 has x = 50, outside the cell [0, 0.3)"},
           {[](GrainRecord& g) { g.y = -1e-9; }, ":6: body 4 has y = -1e-09, outside the cell [0, 0.3)"},
           {[](GrainRecord& g) { g.x = 0.3; }, ":6: body 4 has x = 0.3, outside the cell [0, 0.3)"},
       }) {
    GrainDump g = good;
    move(g.grains[3]);
    write_grain_dump(path, g);
    EXPECT_EQ(reduce(d / "dumps" + " -o " + d / "red", out, d), 1) << says;
    EXPECT_NE(out.find(path + says), std::string::npos) << out;
    EXPECT_TRUE(files_in(d / "red").empty());
  }
  GrainDump g = good;
  g.grains[3].x = 0;  // the cell's edge is in it
  write_grain_dump(path, g);
  EXPECT_EQ(reduce(d / "dumps" + " -o " + d / "red", out, d), 0) << out;
}

// Each contact is dumped once, from its lower body (docs/formats.md): 5 -> 4 was reduced
// (and the same pair in both orders would count twice).
TEST(ReduceCli, ContactWithBodyPNotBelowBodyQIsRefusedNamingFileLineAndValues) {
  Dir d("order");
  write_step(d, 100);
  const std::string path = d / ("dumps/" + contact_dump_name(100));
  const ContactDump good = read_contact_dump(path);
  std::string out;
  ASSERT_EQ(reduce(d / "dumps" + " -o " + d / "red", out, d), 0) << out;  // the ring as written
  fs::remove_all(d / "red");
  ContactDump c = good;
  std::swap(c.contacts[3].body_p, c.contacts[3].body_q);  // line 6: 4 -> 5 becomes 5 -> 4
  write_contact_dump(path, c);
  EXPECT_EQ(reduce(d / "dumps" + " -o " + d / "red", out, d), 1) << out;
  EXPECT_NE(out.find(path + ":6: contact with body_p 5 > body_q 4"), std::string::npos) << out;
  EXPECT_TRUE(files_in(d / "red").empty());
  c = good;
  c.contacts[3].body_q = c.contacts[3].body_p;
  write_contact_dump(path, c);
  EXPECT_EQ(reduce(d / "dumps" + " -o " + d / "red", out, d), 1) << out;
  EXPECT_NE(out.find(path + ":6: contact of body 4 with itself"), std::string::npos) << out;
}
