// The rules of a case's attempt (case_attempt.h): the mpirun words (root, more ranks than
// CPUs, several jobs not bound to one core, none without MPI) and when a failed case is
// retried on fewer ranks.
#include "postproc/study/case_attempt.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace fdem::study;
using Words = std::vector<std::string>;

TEST(StudyCaseAttempt, MpirunWordsFollowRanksCpusJobsAndUser) {
  MpiLaunch m;
  m.mpirun = "mpirun";
  m.ranks = 2;
  m.cpus = 2;
  // Never bound: OpenMPI would put rank 0 of every mpirun on core 0.
  EXPECT_EQ(mpirun_prefix(m), (Words{"mpirun", "-np", "2", "--bind-to", "none"}));
  m.ranks = 4;
  m.as_root = true;
  EXPECT_EQ(mpirun_prefix(m),
            (Words{"mpirun", "-np", "4", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none"}));
  m = MpiLaunch{};
  m.cpus = 2;
  EXPECT_EQ(mpirun_prefix(m), (Words{"mpirun", "-np", "1", "--bind-to", "none"}));
  m.no_mpi = true;  // FDEM_NO_MPI=1
  EXPECT_EQ(mpirun_prefix(m), Words{});
}

TEST(StudyCaseAttempt, AFailedCaseIsRetriedOnlyOnFewerRanks) {
  EXPECT_TRUE(retry_on_fewer_ranks(2, 1));
  EXPECT_TRUE(retry_on_fewer_ranks(8, 4));
  EXPECT_FALSE(retry_on_fewer_ranks(2, 0));  // --retry-ranks 0: off
  EXPECT_FALSE(retry_on_fewer_ranks(1, 1));  // not fewer
  EXPECT_FALSE(retry_on_fewer_ranks(2, 4));
}
