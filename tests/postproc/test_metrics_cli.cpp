// fdem_metrics as the sweep uses it: columns by name, in the order asked; an unknown
// name is refused; the metrics of a hand-made curve whose answers are known.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "temp_dir.h"    // tests/core
#include "test_files.h"  // tests/core

namespace {

struct Output {
  int status = 0;
  std::string text;
};

const std::string kHeader = "step,eps_a,eps_v,sxx,q_over_p,psi6_local,psi6_global\n";
const std::vector<std::string> kRows = {"0,0,0,1e6,0,0.8,0.3\n", "100,0.01,0.001,1.01e6,0.5,0.7,0.2\n",
                                        "200,0.02,-0.001,1.2e6,0.3,0.7,0.2\n", "300,0.03,-0.003,0.99e6,0.3,0.7,0.2\n"};

// The log and the curve file of a test, in a folder of its own.
struct MetricsCli : ::testing::Test {
  fdem::test::TempDir dir{"metrics_cli"};

  Output metrics(const std::string& args) const {
    const std::string log = dir / "metrics.log";
    const int rc = std::system(fmt::format("timeout 60 {} {} > {} 2>&1", FDEM_METRICS_EXE, args, log).c_str());
    return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, fdem::test::slurp(log)};
  }

  // A curve file holding `text`.
  std::string curve_file(const std::string& text) const {
    const std::string p = dir / "curve.csv";
    fdem::test::write_text(p, text);
    return p;
  }

  // q/p rises to 0.5 at eps_a 0.01 and settles at 0.3; sigma_xx leaves 1 MPa ± 5 % in one
  // row of four; psi6 of the first row 0.8.
  std::string curve() const { return curve_file(kHeader + kRows[0] + kRows[1] + kRows[2] + kRows[3]); }
};

}  // namespace

TEST_F(MetricsCli, ColumnsByNameInTheOrderAsked) {
  const std::string csv = curve();
  const Output o = metrics(fmt::format("--no-header --columns lateral_off_target,peak_qp,psi6_local_initial {}", csv));
  EXPECT_EQ(o.status, 0) << o.text;
  EXPECT_EQ(o.text, "0.25,0.5,0.8\n");
  const Output h = metrics(fmt::format("--columns peak_qp,psi6_global_initial {}", csv));
  EXPECT_EQ(h.text, "peak_qp,psi6_global_initial\n0.5,0.3\n");
  const Output all = metrics(csv);  // without --columns: the file name and every metric
  EXPECT_EQ(all.text.rfind("file,eps_a_reached,peak_qp,", 0), 0u) << all.text;
}

TEST_F(MetricsCli, UnknownColumnIsRefused) {
  const std::string csv = curve();
  const Output o = metrics(fmt::format("--columns peak_qp,peak_q {}", csv));
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.text.find("--columns: no metric 'peak_q'"), std::string::npos) << o.text;
}

// Issue 26 part 3, item 8: a NaN row, a header alone, rows in reverse, a row cut short
// and a duplicated row all gave exit 0 with NaN or wrong metrics.
TEST_F(MetricsCli, DamagedCurvesAreRefusedNamingFileAndLine) {
  const std::vector<std::pair<std::string, std::string>> damaged{  // the file, what the message says
      {kHeader + kRows[0] + "100,nan,0.001,1.01e6,0.5,0.7,0.2\n" + kRows[2], ":3: column 'eps_a': 'nan' is not a finite"},
      {kHeader, ":1: a header and no rows"},
      {kHeader + kRows[3] + kRows[2] + kRows[1] + kRows[0], ":3: step 200 comes after step 300 (line 2)"},
      {kHeader + kRows[0] + kRows[1] + kRows[2] + kRows[3].substr(0, 20), ":5: the last row has no line end"},
      {kHeader + kRows[0] + kRows[1] + kRows[2] + kRows[3].substr(0, 33), ":5: the last row has no line end"},
      {kHeader + kRows[0] + kRows[1] + kRows[1] + kRows[2], ":4: step 100 repeats line 3 (a duplicated row)"},
      {kHeader + kRows[0] + "100,0.01,0.001\n" + kRows[2], ":3: 3 fields, header has 7"},
  };
  for (const auto& [text, says] : damaged) {
    const std::string csv = curve_file(text);
    const Output o = metrics("--no-header --columns peak_qp " + csv);
    EXPECT_EQ(o.status, 1) << text << o.text;
    EXPECT_NE(o.text.find("fdem_metrics: " + csv + says), std::string::npos) << text << o.text;
    EXPECT_EQ(o.text.find('\n'), o.text.rfind('\n')) << "one line, the refusal: " << o.text;
  }
}
