#pragma once
// A finished case that the study folder lacks but the committed results hold (a fresh
// checkout, another machine, the next cluster allocation) is restored from there instead
// of run again (docs/study_howto.md, "Continuing from the committed cases"): its curves,
// case.json, DONE and attempts.log, and the packing regenerated from its seed, which
// must reproduce the committed packing.json. A committed case of other parameters
// (grains, strain, rate, time-step factor, pack options, settings) is not this study's:
// left alone.
#include "postproc/study/study_plan.h"

namespace fdem::study {

// Restores case `c` of plan `p` from RESULTS/NAME into STUDY/NAME if it is that run and
// STUDY/NAME does not exist. False (said on stderr) if it cannot: a committed case.json
// that cannot be read, a packing that fourier_gen cannot make or that is not the
// committed one.
bool restore_committed_case(const StudyPlan& p, const PlannedCase& c);

}  // namespace fdem::study
