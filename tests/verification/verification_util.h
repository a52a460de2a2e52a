#pragma once
// Small helpers shared by the contact-law and rigid-body verification tests
// (docs/verification.md, "Contact law and rigid bodies"): run a script, check that it
// ran, pick numbers out of its screen output and columns out of its dumps.
#include "run_helpers.h"

#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fdem::verify {

// The run exited with 0 and printed no LIGGGHTS error.
inline void expect_ok(const test::RunResult& r) {
  ASSERT_EQ(r.exit_code, 0) << r.output.substr(r.output.size() > 4000 ? r.output.size() - 4000 : 0);
  ASSERT_EQ(r.output.find("ERROR"), std::string::npos) << r.output;
}

// The numbers of the last line `TAG v1 v2 ...` (a script's `print "TAG ..."`).
inline std::vector<double> tagged(const std::string& output, const std::string& tag) {
  std::vector<double> values;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(tag + " ", 0) != 0) continue;
    values.clear();
    std::istringstream ls(line.substr(tag.size()));
    double v;
    while (ls >> v) values.push_back(v);
  }
  if (values.empty()) throw std::runtime_error("no line '" + tag + " ...' in the output");
  return values;
}

// Index of a dump column by name (dump custom: "x", "vx"; dump local: "c_pgl[4]").
inline int column(const test::DumpSnapshot& s, const std::string& name) {
  for (std::size_t k = 0; k < s.columns.size(); ++k)
    if (s.columns[k] == name) return static_cast<int>(k);
  throw std::runtime_error("dump has no column " + name);
}

// Rows of a per-atom snapshot by atom id (column "id").
inline std::map<long, std::vector<double>> by_id(const test::DumpSnapshot& s) {
  const int id = column(s, "id");
  std::map<long, std::vector<double>> rows;
  for (const auto& row : s.rows) rows[static_cast<long>(row[id])] = row;
  return rows;
}

// Common -var settings of a run: contact parameters given explicitly, so that the
// analytic answers of the tests do not depend on input_scripts/in.fdem_defaults.
struct ContactParams {
  double kn = 4e8, kt_over_kn = 0.75, gamma_n = 0.0, mu = 0.0, dt = 1e-7;
};
inline std::vector<std::pair<std::string, std::string>> run_vars(const std::string& packing,
                                                                 const std::string& out,
                                                                 const ContactParams& c) {
  auto num = [](double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  };
  return {{"packing", packing}, {"out", out}, {"kn", num(c.kn)},
          {"kt_over_kn", num(c.kt_over_kn)}, {"gamma_n", num(c.gamma_n)},
          {"mu_consolidation", num(c.mu)}, {"dt", num(c.dt)}};
}

}  // namespace fdem::verify
