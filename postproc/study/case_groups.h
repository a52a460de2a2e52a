#pragma once
// A study as an ensemble: its cases grouped by (D3, rate role), each group holding one
// case per seed. The runner names cases d3_<D3>_s<seed> and d3_<D3>_slow4_s<seed>
// (`--seeds N`); older studies named them d3_<D3> (seed 1), d3_<D3>_seed2 (role
// scatter) and d3_<D3>_slow4 (role rate, seed 1). The grouping reads case.json (d3, seed,
// role, rate_factor), never the name, so both namings group alike: main and scatter
// cases are the default-rate group of their D3, rate cases the slower-rate group.
#include "postproc/study/study_case.h"

#include <string>
#include <vector>

namespace fdem::study {

struct CaseGroup {
  double d3 = 0;
  bool slow = false;       // the slower-rate repeat (role rate)
  double rate_factor = 1;  // of the slow group (1 for the default rate)
  std::string id;          // file-name id: "d3_0.12", "d3_0.12_slow4"
  std::string label;       // report label: "D3=0.12", "D3=0.12 rate/4"
  std::string title;       // gnuplot legend: "D_3=0.12", "D_3=0.12(rate/4)"
  std::vector<const StudyCase*> cases;  // finished cases only, by seed
  std::vector<int> seeds() const;
};

// Groups of the finished cases (unfinished ones are in no group: their curves stop
// early), default-rate groups by D3 first, then the slow ones by D3. Pointers into
// `cases`, which must outlive the groups.
std::vector<CaseGroup> group_cases(const std::vector<StudyCase>& cases);

// The group a case belongs to by its D3 and rate (also for an unfinished case, which is
// in no group's `cases`): nullptr if no group has it.
const CaseGroup* find_group(const std::vector<CaseGroup>& groups, const StudyCase& c);

// Group id of a case: "d3_0.12", or "d3_0.12_slow4" for a rate case.
std::string group_id(const StudyCase& c);

// The finished default-rate cases (main and scatter roles) with an odd seed (parity 1),
// an even seed (parity 0) or any seed (parity −1): the claims' samples.
std::vector<const StudyCase*> default_rate_cases(const std::vector<StudyCase>& cases,
                                                 int parity = -1);

// Two cases of the same group with the same seed (an old-named case next to the new
// name of the same run, e.g. d3_0.12 and d3_0.12_s1): the finished one is kept, else the
// one whose name carries the seed, else the first by name. Returns the kept cases (order
// preserved) and one note per case left out.
struct DedupResult {
  std::vector<StudyCase> kept;
  std::vector<std::string> notes;
};
DedupResult drop_duplicate_seeds(std::vector<StudyCase> cases);

// Ensemble: every default-rate D3 group has at least two finished seeds. The claims are
// tested alike either way; the report's figures and its wording follow this.
bool is_ensemble(const std::vector<CaseGroup>& groups);

// "1–4", "1, 3, 5", "1" — the seeds of the default-rate groups (union).
std::string seeds_description(const std::vector<CaseGroup>& groups);

}  // namespace fdem::study
