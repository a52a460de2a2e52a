#pragma once
// A study as a case list (input_scripts/studies/NAME.json, docs/study_howto.md "Case
// lists"): the grains, seeds and strain every case shares, then one entry per case: its
// name, its D3, extra options of `fourier_gen pack` (a sand preset, D2, D8, decays) and
// settings of in.biaxial (pressure, friction, loading path). The batch runner
// (input_scripts/run_study.sh --cases FILE) runs the expanded list.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fdem::study {

struct CaseTemplate {
  std::string name;
  std::string d3;  // as written (the case.json keeps it so)
  std::vector<std::string> pack;                            // fourier_gen pack options
  std::vector<std::pair<std::string, std::string>> vars;    // in.biaxial settings
  std::string role = "main";                                // main | scatter | rate
  std::string reference;                                    // the case it repeats (rate)
  std::string rate_factor = "1";
  std::optional<int> seed;                                  // single-seed studies only
};

struct StudySpec {
  std::string study;
  int grains = 0;
  int seed = 1;
  std::optional<int> seeds;  // ensemble: seeds seed..seed+seeds-1 of every case
  std::string target_strain;
  std::vector<CaseTemplate> cases;
  // The pairs of cases the report compares (case, against); empty: every case against
  // the first.
  std::vector<std::pair<std::string, std::string>> compare;
};

// Reads and checks a case list. Throws std::runtime_error naming the file, the entry
// (cases[K] "NAME") and the key and value for anything it refuses: unknown keys, a
// missing name or d3, names that are not [A-Za-z0-9._-]+ or repeat, a reference to no
// case of the list, a rate factor or target strain that is not a positive number, pack
// options the runner sets itself (--n, --seed, --out, --d3), settings it sets itself
// (target_strain, strain_rate, dump_every, scripts, packing, out, resume), or a value
// with a space or comma (the runner's case lines are words), a "compare" pair naming no
// case of the list.
StudySpec read_study_spec(const std::string& path);

// One case to run, as the runner's case line holds it.
struct CaseLine {
  std::string name, d3;
  int seed = 0;
  std::string role, reference, rate_factor;
  std::vector<std::string> pack;
  std::vector<std::pair<std::string, std::string>> vars;
};

// The cases to run. Ensemble: NAME_s<k> for seeds k, seed-major, first every case that
// repeats no other, then the ones that do (their reference NAME_s<k>), as the runner
// orders the paper's ensemble. Single seed: every case once, with its own seed or the
// study's.
std::vector<CaseLine> expand_cases(const StudySpec& spec);

// "NAME D3 SEED ROLE REF FACTOR PACK VARS": REF "-" for none, PACK the options joined by
// commas ("--sand,toyoura,--d2,0") and VARS NAME=VALUE joined by commas, "-" for none.
std::string format_case_line(const CaseLine& c);

// A case's pack options and its settings (NAME=VALUE) space separated, as case.json
// records them ("" for none).
std::string pack_words(const CaseLine& c);
std::string vars_words(const CaseLine& c);

// The shared settings as KEY=VALUE lines for the runner: N_GRAINS, SEED, SEEDS (empty
// for a single seed), TARGET, STUDY_NAME.
std::string format_study_settings(const StudySpec& spec);

}  // namespace fdem::study
