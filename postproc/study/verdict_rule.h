#pragma once
// The one verdict rule of an ensemble's claims (docs/study_howto.md, "The verdict rule").
// Each part of a claim is judged on all seeds and again on the odd and on the even seeds
// (two disjoint halves, ensemble_claims.h); this file turns those verdicts into the
// claim's. It is monotone: narrow any interval a verdict rests on to one inside it (what
// more seeds do when the mean stays inside the old interval) and no verdict moves from
// holds or does not hold to not resolved, nor from one of them to the other. A half is a
// replication of the part and can only withhold a verdict that it does not replicate,
// never make one; parts combine like a minimum.
#include "postproc/study/trend_check.h"

#include <vector>

namespace fdem::study {

// One part of a claim on all seeds and on the two halves. A half without an interval
// (too few seeds, or no seed of that parity) is not tested: the widest interval.
struct PartVerdicts {
  Verdict all = Verdict::not_tested, odd = Verdict::not_tested, even = Verdict::not_tested;
};

// The part's verdict: holds (does not hold) only if it holds (does not hold) on all seeds
// and on both halves; not tested if all seeds have no data; else not resolved.
Verdict replicated_verdict(const PartVerdicts& part);

// The claim's verdict: combine() of the replicated verdicts of its parts, i.e. any part
// does not hold → does not hold; else any not resolved → not resolved; else any not
// tested → not tested; else (every part holds) holds.
Verdict combine_verdicts(const std::vector<PartVerdicts>& parts);

}  // namespace fdem::study
