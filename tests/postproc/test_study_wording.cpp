// The words of the study report (docs/study.md): every interval an ensemble claim prints
// is named as what it is, a 95 % t-interval (the Welch interval of claim 2 and the discs'
// |M_b| interval of claim 8 once said "95 % interval" and nothing).
#include "postproc/study/case_groups.h"
#include "postproc/study/ensemble_claims.h"
#include "postproc/study/rotation_snapshot.h"

#include "test_study_synthetic.h"

#include <gtest/gtest.h>

#include <regex>

using namespace fdem::study;

TEST(StudyWording, EveryIntervalOfAnEnsembleClaimIsNamedA95PercentTInterval) {
  synthetic::Law law;
  law.seed_noise = 0.02;
  law.random_noise = true;
  law.mb_disc = 1e-4;  // the discs' |M_b| gets an interval of its own
  const auto cases = synthetic::ensemble_study(law, 4);
  const std::vector<const StudyCase*> sample = default_rate_cases(cases);
  const std::regex interval(R"(\[-?[0-9.]+(e[-+]?[0-9]+)?, -?[0-9.]+(e[-+]?[0-9]+)?\])");
  int with_interval = 0;
  for (int number = 1; number <= 9; ++number)
    for (const ClaimPart& part : ensemble_claim_parts(number, sample)) {
      if (!std::regex_search(part.detail, interval)) continue;
      ++with_interval;
      EXPECT_NE(part.detail.find("95 %"), std::string::npos) << "claim " << number << ": " << part.detail;
      EXPECT_NE(part.detail.find("t-interval"), std::string::npos) << "claim " << number << ": " << part.detail;
    }
  EXPECT_GE(with_interval, 9);
}

// The rotation snapshot is titled by the axial strain of its dump's step (it said only
// "step 160000"), from the case's shear.csv; without that row, by the step.
TEST(StudyWording, RotationSnapshotIsTitledByTheAxialStrainOfItsStep) {
  CsvColumns shear;
  shear.names = {"step", "eps_a"};
  shear.values = {{158000, 160000, 162000}, {0.2962, 0.29995, 0.3037}};
  EXPECT_EQ(snapshot_title("D_3 = 0.18", 160000, &shear), "D_3 = 0.18, {/Symbol e}_a = 0.300 (step 160000)");
  EXPECT_EQ(snapshot_title("D_3 = 0.18", 161000, &shear), "D_3 = 0.18, step 161000");
  EXPECT_EQ(snapshot_title("D_3 = 0.18", 160000, nullptr), "D_3 = 0.18, step 160000");
}
