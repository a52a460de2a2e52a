#pragma once
// A finished case between the study folder and the committed results (RESULTS/NAME/,
// docs/study_howto.md "Continuing from the committed cases"): its small files published
// when it ends, and copied back on a machine whose study folder lacks it.
#include <string>

namespace fdem::study {

// Publishes the finished case at `case_dir` to `dest` (RESULTS/NAME): run/shear.csv,
// run/consolidation.csv, case.json, packing/packing.json, DONE, attempts.log and, of a
// cyclic loading, run/cycles.csv. They are gathered in DEST's sibling .NAME.partial, which
// then replaces `dest` whole: a reader sees the old case or the new one. Throws
// std::runtime_error naming a file that is missing or cannot be copied (`dest` is left
// as it was).
void publish_case(const std::string& case_dir, const std::string& dest);

// Copies the committed case `src` (RESULTS/NAME) into the new folder `into` in the layout
// of a study's case: case.json, attempts.log and consolidated_micro.csv (those it has)
// at the top, the curves in run/; DONE as published, else one saying where the case came
// from. Throws std::runtime_error naming what is missing or cannot be copied.
void copy_committed_case(const std::string& src, const std::string& into);

}  // namespace fdem::study
