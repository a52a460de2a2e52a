#include "postproc/study/verdict_rule.h"

namespace fdem::study {

Verdict replicated_verdict(const PartVerdicts& part) {
  if (part.all == Verdict::not_tested) return Verdict::not_tested;
  // Only a unanimous verdict stands. Were a half's not resolved let through while its
  // opposite verdict demotes, more seeds that resolve that half could turn holds into
  // not resolved.
  const bool decided = part.all == Verdict::holds || part.all == Verdict::does_not_hold;
  if (decided && part.odd == part.all && part.even == part.all) return part.all;
  return Verdict::not_resolved;
}

Verdict combine_verdicts(const std::vector<PartVerdicts>& parts) {
  std::vector<Verdict> replicated;
  for (const auto& p : parts) replicated.push_back(replicated_verdict(p));
  return combine(replicated);
}

}  // namespace fdem::study
