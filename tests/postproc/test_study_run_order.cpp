// The order the runner starts the cases in (study_runner.h): a rate case waits for its
// reference's consolidated state, so the rate cases go last, each part in list order.
#include "postproc/study/study_runner.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace fdem::study;

TEST(StudyRunOrder, RateCasesStartAfterEveryOtherCaseInListOrder) {
  std::vector<PlannedCase> cases;
  for (const auto& [name, role] : std::vector<std::pair<std::string, std::string>>{
           {"a_s1", "main"}, {"a_slow4_s1", "rate"}, {"b_s1", "main"}, {"a_s2", "scatter"}, {"a_slow4_s2", "rate"}}) {
    PlannedCase c;
    c.line.name = name;
    c.line.role = role;
    cases.push_back(c);
  }
  std::vector<std::string> names;
  for (const auto& c : run_order(cases)) names.push_back(c.line.name);
  EXPECT_EQ(names, (std::vector<std::string>{"a_s1", "b_s1", "a_s2", "a_slow4_s1", "a_slow4_s2"}));
}
