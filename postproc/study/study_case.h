#pragma once
// One case of a study as the batch runner (input_scripts/run_study.sh) leaves it:
//   STUDY/NAME/case.json       written by the runner: d3, seed, role, rate, timings
//   STUDY/NAME/packing/        the `fourier_gen pack` folder (packing.json, grains.csv)
//   STUDY/NAME/run/            OUT_DIR of in.biaxial (shear.csv, consolidation.csv, ...)
//   STUDY/NAME/DONE            present only once the case finished
#include "postproc/study/case_metrics.h"
#include "postproc/study/csv_columns.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fdem::study {

// Role of a case in the study: the D3 series, the second seed (sample scatter) or the
// slower-rate repeat (rate sensitivity). Scatter and rate cases name their reference.
enum class CaseRole { main, scatter, rate };

struct StageTiming {
  double wall_s = 0;
  long long steps = 0;
};

struct StudyCase {
  std::string name, dir;
  double d3 = 0;
  int seed = 0;
  int n_grains = 0;
  int ranks = 0;
  std::string integrator;  // of the grains (case.json; "" if not recorded)
  CaseRole role = CaseRole::main;
  std::string reference;  // for scatter/rate cases: the case they repeat
  double strain_rate = 0, rate_factor = 1, target_strain = 0;
  bool done = false;
  std::map<std::string, StageTiming> stages;  // pack, consolidate, shear
  // When the case started (the time stamp of its first attempt in attempts.log, less the
  // pack time before it) and finished (the time stamp in DONE), s since the epoch; nullopt
  // where the file is missing or holds no UTC time stamp (cases published without them).
  std::optional<double> started_s, finished_s;
  CsvColumns shear;
  CaseMetrics metrics;
};

// Reads one case folder. Throws std::runtime_error naming the file for a missing or
// malformed case.json or shear.csv; a missing consolidation.csv or packing only makes
// the solid fraction NaN.
StudyCase load_study_case(const std::string& dir, const MetricOptions& opt = {});

// Every subfolder of `study_dir` that has a case.json, sorted by (role, d3, name).
std::vector<StudyCase> load_study(const std::string& study_dir, const MetricOptions& opt = {});

// Solid fraction at the end of consolidation: consolidation.csv's solid_fraction column
// if present, else (sum of packing/grains.csv areas) / (Lx·Ly of packing.json ·
// (1 − eps_v of the last consolidation row)). NaN if the data are not there.
double initial_solid_fraction(const std::string& case_dir);

const char* role_name(CaseRole r);

}  // namespace fdem::study
