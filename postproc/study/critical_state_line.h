#pragma once
// The critical state line of a case-list study (docs/loading_paths.md "Critical state"):
// the drained cases of one sample (the same D3, pack options and settings but the
// pressure) at several pressures form a series; every case's critical state is detected
// at the end of its curve (postproc/study/critical_state.h) and the series is fitted with
//   M = q/p at the critical state, mean over the cases that reached it, with its 95 %
//       t-interval, and
//   e = e_1MPa − λ ln(p / 1 MPa), least squares over those cases, with λ's 95 %
//       t-interval,
// e the void ratio (1 − φ)/φ. Every case also gets its stiffness number κ = k_n/(p d t),
// with a warning below 1000, where the grains are no longer rigid against p.
#include <string>
#include <vector>

#include "postproc/study/critical_state.h"
#include "postproc/study/case_groups.h"
#include "postproc/study/ensemble_stats.h"
#include "postproc/study/study_spec.h"

namespace fdem::study {

struct CriticalStatePoint {
  const StudyCase* c = nullptr;
  std::string group;
  CriticalStateEstimate cs;
  double void_ratio = 0;
  double stiffness_number = 0;  // NaN without the packing's grain size
};

struct CriticalStateSeries {
  std::string label;                      // the groups' names, joined
  std::vector<CriticalStatePoint> points;  // every finished case of the series
  SampleStats m;                           // q/p at the critical state (reached cases)
  SlopeFit line;                           // e against ln(p / 1 MPa) (reached cases)
  double lambda() const { return -line.slope; }
};

// The series of `spec` (groups in entry order, from group_by_entry): drained entries
// (no `loading` setting, or drained) that differ from each other only in `pressure`, two
// pressures at least. `kn`: the contact stiffness of cases that do not set `kn`.
std::vector<CriticalStateSeries> critical_state_series(const StudySpec& spec, const std::vector<CaseGroup>& groups,
                                                       double kn, const CriticalStateCriteria& criteria = {});

// The report's section on them ("" for no series).
std::string critical_state_markdown(const std::vector<CriticalStateSeries>& series,
                                    const CriticalStateCriteria& criteria);

}  // namespace fdem::study
