#pragma once
// What the batch runner (input_scripts/run_study.sh through fdem_case) records per case:
// CASE/timing.env, the stage wall times, steps and attempts while the case runs (it
// survives interruptions), and CASE/case.json, the parameters plus those timings, read by
// the report (study_case.h) and bench/bench_study.sh. case.json keeps the layout the
// runner has always written (bench_study.sh reads it as text) and each number as it was
// given ("target_strain": 0.30 stays 0.30).
#include <optional>
#include <string>

namespace fdem::study {

// A number kept as the text it was written as, so that files keep their formatting; the
// text is always a valid JSON number.
class JsonNumber {
 public:
  JsonNumber() = default;  // "0"
  // Throws std::invalid_argument naming `what` unless `text` is a JSON number (no blanks,
  // no leading '+' or zeros, no "inf"/"nan").
  static JsonNumber parse(const std::string& text, const std::string& what);
  // `value` with 3 decimals ("%.3f", as the runner has always written wall times).
  static JsonNumber fixed3(double value);
  const std::string& text() const { return text_; }
  double value() const { return value_; }
  bool operator==(const JsonNumber& o) const { return text_ == o.text_; }
  bool operator!=(const JsonNumber& o) const { return !(*this == o); }

 private:
  std::string text_ = "0";
  double value_ = 0;
};

// The stages' wall times (s) and steps, summed over the attempts, and the attempt count.
// While a solver runs, `solver_*` hold when it started (s since the epoch) and the two
// stage times then (see case_timing.h, settle_attempt).
struct CaseTiming {
  JsonNumber pack_s, consolidate_s, shear_s;
  long long consolidate_steps = 0, shear_steps = 0;
  int attempts = 0;
  std::optional<double> solver_start;
  JsonNumber solver_consolidate_s0, solver_shear_s0;
};

// CASE/timing.env: "key=value" lines (pack_s, consolidate_s, shear_s, consolidate_steps,
// shear_steps, attempts, and solver_start, solver_consolidate_s0, solver_shear_s0 while a
// solver runs). read_timing() gives the zero timing if the file does not exist and throws
// std::runtime_error naming file:line for a line that is not key=value, an unknown key
// or a value that is not a number (an integer for steps and attempts).
CaseTiming read_timing(const std::string& case_dir);
void write_timing(const std::string& case_dir, const CaseTiming& t);  // atomically
std::string format_timing(const CaseTiming& t);

// One case.json.
struct CaseRecord {
  std::string name;
  JsonNumber d3;
  int seed = 0;
  std::string role = "main";  // main | scatter | rate
  std::string reference;      // scatter and rate cases: the case they repeat; else ""
  int n_grains = 0, ranks = 0;
  JsonNumber strain_rate, rate_factor, target_strain, inertial_target;
  std::string status;  // running | done
  // The integrator of the grains the solver chose (its log's "fdem/integrator: X" line:
  // rigid2d, multisphere or spheres); "" while unknown (not run yet, or a case.json
  // written before the field existed).
  std::string integrator;
  // The time step over the critical step the runner gave the solver (in.fdem_defaults
  // dt_safety); nullopt in a case.json written before the field existed, all of which
  // ran at 0.2 (kDtSafetyBeforeRecorded).
  std::optional<JsonNumber> dt_safety;
  // A case of a case list (study_spec.h): its extra fourier_gen pack options, space
  // separated ("--sand toyoura --d2 0"), and its in.biaxial settings ("pressure=3e6");
  // "" for none, and then not written (the paper's cases keep their case.json).
  std::string pack, vars;
  CaseTiming timing;   // attempts, stage wall times and steps (the solver_* are not written)
};

// The text of case.json, in the runner's layout:
//   {
//     "name": "d3_0.12", "d3": 0.12, "seed": 1, "role": "main", "reference": "",
//     "n_grains": 2000, "ranks": 2, "strain_rate": 1.00117, "rate_factor": 1,
//     "target_strain": 0.30, "inertial_target": 6.7e-4, "status": "done",
//     "integrator": "rigid2d", "dt_safety": 0.2, "attempts": 1,
//                                   (no "integrator" while it is "", no "dt_safety" if unset)
//     "pack": "--sand toyoura", "vars": "pressure=3e6",   (each only when not "")
//     "stages": {
//       "pack": {"wall_s": 2.223, "steps": 0},
//       "consolidate": {"wall_s": 151.145, "steps": 46000},
//       "shear": {"wall_s": 360.628, "steps": 112125}
//     }
//   }
std::string format_case_json(const CaseRecord& r);

// Reads case.json text as format_case_json() writes it, numbers kept as written (so that
// format_case_json(parse_case_json(t)) == t). Throws std::runtime_error naming `path` for
// malformed JSON, a missing key or a value of the wrong type.
CaseRecord parse_case_json(const std::string& text, const std::string& path);
CaseRecord read_case_json(const std::string& path);

// Writes CASE/case.json atomically. Throws std::invalid_argument for a record that is not
// a case: empty name or status, role not main/scatter/rate, seed < 0, n_grains or
// ranks < 1, attempts < 0.
void write_case_json(const std::string& case_dir, const CaseRecord& r);

// write-case-json's options, numbers as the text they were given in.
struct CaseRecordText {
  std::string case_dir, name, d3, seed, role = "main", reference, n_grains, ranks, strain_rate, rate_factor,
      target_strain, inertial_target, status, dt_safety, pack, vars;
};

// The record of those options for case.json: timings from CASE/timing.env, the integrator
// from the solver's attempt logs. Throws std::invalid_argument naming the option for a
// number that is not one (a count that is not an integer >= its least value).
CaseRecord case_record_from_text(const CaseRecordText& t);

// What makes two cases the very same run.
struct CaseIdentity {
  double d3 = 0;
  int seed = 0, n_grains = 0;
  double target_strain = 0, rate_factor = 1, strain_rate = 0;
  std::optional<double> dt_safety;  // unset: any time step
  std::string pack, vars;           // as CaseRecord's; a case.json without them: ""
};

// The time step factor of every case whose case.json has no "dt_safety": the only
// default in.fdem_defaults had until the field was recorded.
inline constexpr double kDtSafetyBeforeRecorded = 0.2;

// Whether `case_dir` holds that run, finished: CASE/DONE and CASE/case.json exist, seed
// and n_grains are equal, d3, target_strain, rate_factor and strain_rate (and dt_safety
// when `want` has one; kDtSafetyBeforeRecorded for a case.json without it) equal to 1e-5
// relative (plus 1e-12), pack and vars the same text. Any case.json the report reads is accepted (a missing key means
// "not the same"); `why` says what differs. Throws std::runtime_error for malformed JSON.
bool is_same_finished_case(const std::string& case_dir, const CaseIdentity& want,
                           std::string* why = nullptr);

}  // namespace fdem::study
