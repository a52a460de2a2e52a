// The batch runner's data handling (fdem_case; postproc/study/case_csv, case_record,
// case_timing, solver_log): merging the shear curves of a case's attempts, case.json and
// timing.env, the split of wall time between the stages, the progress line, the time step
// of a log and the restart file to resume from; and the fdem_case executable itself.
#include "postproc/study/case_csv.h"
#include "postproc/study/case_record.h"
#include "postproc/study/case_timing.h"
#include "postproc/study/solver_log.h"
#include "postproc/study/study_case.h"

#include "error_of.h"
#include "temp_dir.h"
#include "test_files.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;
using namespace fdem::study;
using fdem::test::error_of;
using fdem::test::slurp;

namespace {

void put(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  fdem::test::write_text(p, text);
}

// Shear rows "step,eps_a,q" for steps first, first + 10, ... last, q tagged by `tag`.
std::string shear_rows(int first, int last, int tag) {
  std::string out;
  for (int s = first; s <= last; s += 10) out += fmt::format("{},{:.3f},{}.5e5\n", s, 1e-4 * (s - 1000), tag);
  return out;
}

const char* kHeader = "step,eps_a,q\n";

// Files left next to `p` by an atomic write (FILE.tmpPID...).
int temporaries_next_to(const fs::path& p) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(p.parent_path()))
    if (e.path().filename().string().rfind(p.filename().string() + ".tmp", 0) == 0) ++n;
  return n;
}

}  // namespace

// --- CSV merge ------------------------------------------------------------------------

TEST(CaseCsvMerge, ResumedRowsReplaceTheOverlappingStepsAndKeepTheirText) {
  const fdem::test::TempDir tmp("case_merge");
  const fs::path d = tmp.path;
  put(d / "a.csv", std::string(kHeader) + shear_rows(1000, 1230, 1));  // killed at 1230
  put(d / "b.csv", std::string(kHeader) + shear_rows(1200, 1500, 2));  // resumed from 1200
  const std::string merged = merge_csv_parts({(d / "a.csv").string(), (d / "b.csv").string()});
  EXPECT_EQ(merged, std::string(kHeader) + shear_rows(1000, 1190, 1) + shear_rows(1200, 1500, 2));
  // Three parts, the third resumed from a step inside the second.
  put(d / "c.csv", std::string(kHeader) + shear_rows(1350, 1600, 3));
  EXPECT_EQ(merge_csv_parts({(d / "a.csv").string(), (d / "b.csv").string(), (d / "c.csv").string()}),
            std::string(kHeader) + shear_rows(1000, 1190, 1) + shear_rows(1200, 1340, 2) +
                shear_rows(1350, 1600, 3));
}

TEST(CaseCsvMerge, ARowCutShortByTheInterruptionAndCommentsAreDropped) {
  const fdem::test::TempDir tmp("case_merge_cut");
  const fs::path d = tmp.path;
  put(d / "a.csv", std::string("# fix fdem/csv\n") + kHeader + shear_rows(1000, 1050, 1) + "1060,0.00");
  put(d / "b.csv", std::string(kHeader) + shear_rows(1050, 1100, 2));
  EXPECT_EQ(merge_csv_parts({(d / "a.csv").string(), (d / "b.csv").string()}),
            std::string(kHeader) + shear_rows(1000, 1040, 1) + shear_rows(1050, 1100, 2));
}

TEST(CaseCsvMerge, AHeaderMismatchIsRefusedWithFileAndLine) {
  const fdem::test::TempDir tmp("case_merge_header");
  const fs::path d = tmp.path;
  put(d / "a.csv", std::string(kHeader) + shear_rows(1000, 1050, 1));
  put(d / "b.csv", "# resumed\nstep,eps_a,q,p\n1050,0.005,1e5,1e6\n");
  const fs::path out = d / "merged.csv";
  const std::string e = error_of(
      [&] { merge_csv_files({(d / "a.csv").string(), (d / "b.csv").string()}, out.string()); });
  EXPECT_NE(e.find((d / "b.csv").string() + ":2:"), std::string::npos) << e;
  EXPECT_NE(e.find("'step,eps_a,q,p'"), std::string::npos) << e;
  EXPECT_NE(e.find("'step,eps_a,q'"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(out));  // nothing written
  EXPECT_EQ(temporaries_next_to(out), 0);
}

TEST(CaseCsvMerge, AMissingFileABadRowAndNoStepColumnAreRefused) {
  const fdem::test::TempDir tmp("case_merge_bad");
  const fs::path d = tmp.path;
  put(d / "a.csv", std::string(kHeader) + shear_rows(1000, 1050, 1));
  std::string e = error_of([&] { merge_csv_parts({(d / "a.csv").string(), (d / "missing.csv").string()}); });
  EXPECT_NE(e.find("cannot open " + (d / "missing.csv").string()), std::string::npos) << e;
  // A complete row with a field too few in the middle is damage, not an interruption.
  put(d / "b.csv", std::string(kHeader) + "1000,0,1e5\n1010,0.001\n1020,0.002,1e5\n");
  e = error_of([&] { merge_csv_parts({(d / "b.csv").string()}); });
  EXPECT_NE(e.find((d / "b.csv").string() + ":3: 2 fields, header has 3"), std::string::npos) << e;
  put(d / "c.csv", std::string(kHeader) + "1000,0,1e5\n1010,zero,1e5\n");
  e = error_of([&] { merge_csv_parts({(d / "c.csv").string()}); });
  EXPECT_NE(e.find((d / "c.csv").string() + ":3: column 'eps_a': 'zero' is not a number"), std::string::npos)
      << e;
  put(d / "d.csv", "time,eps_a\n0,0\n");
  e = error_of([&] { merge_csv_parts({(d / "d.csv").string()}); });
  EXPECT_NE(e.find((d / "d.csv").string() + ":1: no column 'step'"), std::string::npos) << e;
  put(d / "e.csv", "");
  e = error_of([&] { merge_csv_parts({(d / "e.csv").string()}); });
  EXPECT_NE(e.find("no header line"), std::string::npos) << e;
  EXPECT_NE(error_of([&] { merge_csv_parts({}); }), "");
}

TEST(CaseCsvMerge, TheOutputMayBeAPartAndIsWrittenAtomically) {
  const fdem::test::TempDir tmp("case_merge_inplace");
  const fs::path d = tmp.path;
  put(d / "a.csv", std::string(kHeader) + shear_rows(1000, 1050, 1));
  put(d / "b.csv", std::string(kHeader) + shear_rows(1030, 1060, 2));
  merge_csv_files({(d / "a.csv").string(), (d / "b.csv").string()}, (d / "a.csv").string());
  EXPECT_EQ(slurp(d / "a.csv"), std::string(kHeader) + shear_rows(1000, 1020, 1) + shear_rows(1030, 1060, 2));
  EXPECT_EQ(temporaries_next_to(d / "a.csv"), 0);
}

TEST(CaseCsvMerge, CaseAttemptsMergeInAttemptOrderAndKeepTheFirstAttempt) {
  const fdem::test::TempDir tmp("case_attempts");
  const fs::path c = tmp.path;
  // No resumed attempt: nothing to do, run/shear.csv untouched.
  put(c / "run" / "shear.csv", std::string(kHeader) + shear_rows(1000, 1500, 1));
  EXPECT_FALSE(merge_case_attempts(c.string()));
  EXPECT_FALSE(fs::exists(c / "run" / "shear.attempt1.csv"));
  // Interrupted (only the .part), resumed twice: resume2, then resume10 (numeric order).
  fs::remove(c / "run" / "shear.csv");
  const std::string first = std::string(kHeader) + shear_rows(1000, 1230, 1);
  put(c / "run" / "shear.csv.part", first);
  put(c / "resume2" / "shear.csv", std::string(kHeader) + shear_rows(1200, 1370, 2));
  put(c / "resume10" / "shear.csv", std::string(kHeader) + shear_rows(1350, 1500, 10));
  put(c / "resume3" / "shear.csv", "");  // an attempt that died before its first row
  fs::create_directories(c / "resumeX");
  EXPECT_EQ(case_shear_parts(c.string()),
            (std::vector<std::string>{(c / "resume2" / "shear.csv").string(),
                                      (c / "resume10" / "shear.csv").string()}));
  EXPECT_TRUE(merge_case_attempts(c.string()));
  const std::string whole =
      std::string(kHeader) + shear_rows(1000, 1190, 1) + shear_rows(1200, 1340, 2) + shear_rows(1350, 1500, 10);
  EXPECT_EQ(slurp(c / "run" / "shear.csv"), whole);
  EXPECT_EQ(slurp(c / "run" / "shear.attempt1.csv"), first);
  // Again (e.g. after one more attempt): the first attempt's file is not replaced by the merge.
  EXPECT_TRUE(merge_case_attempts(c.string()));
  EXPECT_EQ(slurp(c / "run" / "shear.attempt1.csv"), first);
  EXPECT_EQ(slurp(c / "run" / "shear.csv"), whole);
}

TEST(CaseCsvMerge, LiveCsvPrefersTheFinishedFile) {
  const fdem::test::TempDir tmp("case_live");
  const fs::path d = tmp.path;
  const std::string p = (d / "shear.csv").string();
  EXPECT_EQ(live_csv(p), p);
  put(p + ".part", "step\n");
  EXPECT_EQ(live_csv(p), p + ".part");
  put(p, "");
  EXPECT_EQ(live_csv(p), p + ".part");  // empty: still the .part
  put(p, "step\n");
  EXPECT_EQ(live_csv(p), p);
}

// --- case.json --------------------------------------------------------------------------

namespace {

// A case.json as the runner wrote it before fdem_case (out/study, d3_0.12_seed2).
const char* kCaseJson = R"({
  "name": "d3_0.12_seed2", "d3": 0.12, "seed": 2, "role": "scatter", "reference": "d3_0.12",
  "n_grains": 2000, "ranks": 2, "strain_rate": 1.00117, "rate_factor": 1,
  "target_strain": 0.30, "inertial_target": 6.7e-4, "status": "done",
  "attempts": 1,
  "stages": {
    "pack": {"wall_s": 2.058, "steps": 0},
    "consolidate": {"wall_s": 151.243, "steps": 46000},
    "shear": {"wall_s": 658.850, "steps": 112125}
  }
}
)";

CaseRecord example_record() {
  CaseRecord r;
  r.name = "d3_0.06_slow4";
  r.d3 = JsonNumber::parse("0.06", "d3");
  r.seed = 1;
  r.role = "rate";
  r.reference = "d3_0.06";
  r.n_grains = 200;
  r.ranks = 2;
  r.strain_rate = JsonNumber::parse("0.25", "strain_rate");
  r.rate_factor = JsonNumber::parse("0.25", "rate_factor");
  r.target_strain = JsonNumber::parse("0.30", "target_strain");
  r.inertial_target = JsonNumber::parse("6.7e-4", "inertial_target");
  r.status = "running";
  r.timing.attempts = 2;
  r.timing.pack_s = JsonNumber::parse("1.612", "pack_s");
  r.timing.consolidate_s = JsonNumber::parse("0", "consolidate_s");
  r.timing.shear_s = JsonNumber::parse("66.953", "shear_s");
  r.timing.consolidate_steps = 78000;
  r.timing.shear_steps = 112736;
  return r;
}

}  // namespace

TEST(CaseJson, RoundTripKeepsTheRunnersLayoutAndNumbersByteForByte) {
  const CaseRecord r = parse_case_json(kCaseJson, "case.json");
  EXPECT_EQ(r.name, "d3_0.12_seed2");
  EXPECT_DOUBLE_EQ(r.d3.value(), 0.12);
  EXPECT_EQ(r.seed, 2);
  EXPECT_EQ(r.role, "scatter");
  EXPECT_EQ(r.reference, "d3_0.12");
  EXPECT_EQ(r.n_grains, 2000);
  EXPECT_EQ(r.target_strain.text(), "0.30");
  EXPECT_EQ(r.inertial_target.text(), "6.7e-4");
  EXPECT_EQ(r.timing.shear_s.text(), "658.850");
  EXPECT_EQ(r.timing.consolidate_steps, 46000);
  EXPECT_EQ(r.timing.shear_steps, 112125);
  EXPECT_EQ(format_case_json(r), kCaseJson);
}

TEST(CaseJson, WrittenFileReadsBackAndTheReportReadsIt) {
  const fdem::test::TempDir tmp("case_json_write");
  const fs::path c = tmp.path / "d3_0.06_slow4";
  fs::create_directories(c / "run");
  const CaseRecord r = example_record();
  write_case_json(c.string(), r);
  EXPECT_EQ(temporaries_next_to(c / "case.json"), 0);
  const std::string text = slurp(c / "case.json");
  EXPECT_EQ(format_case_json(read_case_json((c / "case.json").string())), text);
  EXPECT_NE(text.find("\"target_strain\": 0.30, \"inertial_target\": 6.7e-4, \"status\": \"running\",\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("    \"consolidate\": {\"wall_s\": 0, \"steps\": 78000},\n"), std::string::npos) << text;
  // The report's reader (study_case.h) sees the same case.
  put(c / "run" / "shear.csv", "step,time,eps_a,eps_v,p,q,q_over_p\n1000,0,0,0,1e6,0,0\n1010,0,0.001,0,1e6,1e5,0.1\n");
  const StudyCase s = load_study_case(c.string());
  EXPECT_EQ(s.name, "d3_0.06_slow4");
  EXPECT_DOUBLE_EQ(s.d3, 0.06);
  EXPECT_EQ(s.role, CaseRole::rate);
  EXPECT_EQ(s.reference, "d3_0.06");
  EXPECT_DOUBLE_EQ(s.rate_factor, 0.25);
  EXPECT_DOUBLE_EQ(s.target_strain, 0.3);
  EXPECT_DOUBLE_EQ(s.stages.at("shear").wall_s, 66.953);
  EXPECT_EQ(s.stages.at("consolidate").steps, 78000);
}

TEST(CaseJson, NumbersMustBeJsonNumbers) {
  for (const char* ok : {"0", "0.30", "6.7e-4", "-0.5", "1E+5", "1e-05", "2000"})
    EXPECT_EQ(JsonNumber::parse(ok, "x").text(), ok);
  for (const char* bad : {"", ".5", "+1", "01", "1.", "nan", "inf", "1e", "0x10", " 1", "1 "})
    EXPECT_THROW(JsonNumber::parse(bad, "--target-strain"), std::invalid_argument) << "'" << bad << "'";
  EXPECT_NE(error_of([] { JsonNumber::parse(".5", "--d3"); }).find("--d3: '.5' is not a number"),
            std::string::npos);
  EXPECT_EQ(JsonNumber::fixed3(1.23456).text(), "1.235");
  EXPECT_EQ(JsonNumber::fixed3(-0.0001).text(), "0.000");
}

TEST(CaseJson, RecordsThatAreNoCaseAndMalformedFilesAreRefused) {
  const fdem::test::TempDir tmp("case_json_bad");
  const fs::path c = tmp.path;
  CaseRecord r = example_record();
  r.role = "slow";
  EXPECT_THROW(write_case_json(c.string(), r), std::invalid_argument);
  r = example_record();
  r.n_grains = 0;
  EXPECT_THROW(write_case_json(c.string(), r), std::invalid_argument);
  r = example_record();
  r.status = "";
  EXPECT_THROW(write_case_json(c.string(), r), std::invalid_argument);
  EXPECT_FALSE(fs::exists(c / "case.json"));
  // A key missing, a number as a string, broken JSON: named with the file.
  std::string text = kCaseJson;
  std::string e = error_of([&] { parse_case_json(text.replace(text.find("\"seed\": 2, "), 11, ""), "x/case.json"); });
  EXPECT_NE(e.find("x/case.json: no key 'seed'"), std::string::npos) << e;
  text = kCaseJson;
  e = error_of([&] { parse_case_json(text.replace(text.find("0.30"), 4, "\"0.30\""), "x/case.json"); });
  EXPECT_NE(e.find("x/case.json: 'target_strain' is not a number"), std::string::npos) << e;
  e = error_of([] { parse_case_json("{\"name\": ", "x/case.json"); });
  EXPECT_NE(e.find("x/case.json: "), std::string::npos) << e;
  e = error_of([&] { read_case_json((c / "none.json").string()); });
  EXPECT_NE(e.find("cannot open"), std::string::npos) << e;
}

TEST(CaseJson, SameFinishedCaseComparesTheRunNotTheName) {
  const fdem::test::TempDir tmp("case_same");
  const fs::path c = tmp.path / "d3_0.12_seed2";
  fs::create_directories(c);
  put(c / "case.json", kCaseJson);
  const CaseIdentity want{0.12, 2, 2000, 0.3, 1, 1.00117};
  std::string why;
  EXPECT_FALSE(is_same_finished_case(c.string(), want, &why));  // no DONE yet
  EXPECT_NE(why.find("not finished"), std::string::npos) << why;
  put(c / "DONE", "2026-01-01T00:00:00Z\n");
  EXPECT_TRUE(is_same_finished_case(c.string(), want, &why)) << why;
  CaseIdentity w = want;
  w.strain_rate = 1.00117 * (1 + 1e-6);  // printed with 6 digits: equal
  EXPECT_TRUE(is_same_finished_case(c.string(), w));
  for (auto change : std::vector<std::function<void(CaseIdentity&)>>{
           [](CaseIdentity& x) { x.seed = 1; }, [](CaseIdentity& x) { x.n_grains = 200; },
           [](CaseIdentity& x) { x.d3 = 0.18; }, [](CaseIdentity& x) { x.target_strain = 0.2; },
           [](CaseIdentity& x) { x.rate_factor = 0.25; }, [](CaseIdentity& x) { x.strain_rate = 0.5; }}) {
    w = want;
    change(w);
    EXPECT_FALSE(is_same_finished_case(c.string(), w, &why));
    EXPECT_FALSE(why.empty());
  }
  // The synthetic report fixtures' compact case.json lacks nothing needed here either.
  put(c / "case.json", R"({"d3": 0.12, "seed": 2, "n_grains": 2000, "target_strain": 0.3})");
  EXPECT_FALSE(is_same_finished_case(c.string(), want, &why));
  EXPECT_NE(why.find("lacks"), std::string::npos) << why;
  put(c / "case.json", "{");
  EXPECT_THROW(is_same_finished_case(c.string(), want), std::runtime_error);
}

// --- timing.env and the stage split ----------------------------------------------------

TEST(CaseTiming, TimingEnvRoundTripDefaultsAndErrors) {
  const fdem::test::TempDir tmp("case_timing");
  const fs::path c = tmp.path;
  CaseTiming t = read_timing(c.string());  // no file: zeros
  EXPECT_EQ(t.attempts, 0);
  EXPECT_EQ(t.shear_s.text(), "0");
  EXPECT_EQ(format_timing(t),
            "pack_s=0\nconsolidate_s=0\nshear_s=0\nconsolidate_steps=0\nshear_steps=0\nattempts=0\n");
  // The file the runner wrote before fdem_case reads back unchanged.
  const std::string old = "pack_s=1.612\nconsolidate_s=0\nshear_s=66.953\nconsolidate_steps=78000\n"
                          "shear_steps=112736\nattempts=1\n";
  put(c / "timing.env", old);
  t = read_timing(c.string());
  EXPECT_EQ(format_timing(t), old);
  start_solver(t, 1700000000.25);
  write_timing(c.string(), t);
  EXPECT_EQ(temporaries_next_to(c / "timing.env"), 0);
  const CaseTiming back = read_timing(c.string());
  ASSERT_TRUE(back.solver_start.has_value());
  EXPECT_DOUBLE_EQ(*back.solver_start, 1700000000.25);
  EXPECT_EQ(back.solver_shear_s0.text(), "66.953");
  EXPECT_EQ(format_timing(back), format_timing(t));

  put(c / "timing.env", "pack_s=1\nshear_s\n");
  EXPECT_NE(error_of([&] { read_timing(c.string()); }).find("timing.env:2: 'shear_s' is not key=value"),
            std::string::npos);
  put(c / "timing.env", "pack_s=1\nwall=3\n");
  EXPECT_NE(error_of([&] { read_timing(c.string()); }).find("timing.env:2: unknown key 'wall'"),
            std::string::npos);
  put(c / "timing.env", "attempts=1.5\n");
  EXPECT_NE(error_of([&] { read_timing(c.string()); }).find("timing.env:1: attempts: '1.5' is not an integer"),
            std::string::npos);
}

TEST(CaseTiming, AnAttemptIsSplitBetweenTheStagesAndAddsUpToItsWallTime) {
  CaseTiming t;
  t.consolidate_s = JsonNumber::parse("10", "c");
  t.shear_s = JsonNumber::parse("5", "s");
  start_solver(t, 1000);
  // The monitor's polls: 2 s of consolidation, then 3 s of shear.
  add_stage_time(t, Stage::consolidate, 2);
  add_stage_time(t, Stage::shear, 3);
  EXPECT_EQ(t.consolidate_s.text(), "12.000");
  EXPECT_EQ(t.shear_s.text(), "8.000");
  // The attempt took 7.5 s and ended in the shear: the remainder (last partial poll) is shear.
  settle_attempt(t, 7.5, Stage::shear);
  EXPECT_EQ(t.consolidate_s.text(), "12.000");
  EXPECT_EQ(t.shear_s.text(), "10.500");  // 5 + 7.5 - 2
  EXPECT_FALSE(t.solver_start.has_value());
  EXPECT_THROW(settle_attempt(t, 1, Stage::shear), std::logic_error);  // not started

  // An attempt that never reached the shear is all consolidation.
  start_solver(t, 2000);
  add_stage_time(t, Stage::consolidate, 4);
  settle_attempt(t, 4.25, Stage::consolidate);
  EXPECT_EQ(t.consolidate_s.text(), "16.250");
  EXPECT_EQ(t.shear_s.text(), "10.500");
  add_pack_time(t, 1.0004);
  EXPECT_EQ(t.pack_s.text(), "1.000");
}

TEST(CaseTiming, AConsolidationShorterThanAPollEndsWhenItsRestartFileWasWritten) {
  // The polls saw only the shear; consolidated.restart, written 2.5 s into the attempt,
  // says when the consolidation ended.
  const fdem::test::TempDir tmp("case_consolidated_at");
  const fs::path run = tmp.path / "run";
  fs::create_directories(run);
  CaseTiming t;
  t.shear_s = JsonNumber::parse("1", "s");
  const double start = std::floor(now_s()) - 100.0;
  start_solver(t, start);
  add_stage_time(t, Stage::shear, 6);
  EXPECT_FALSE(consolidation_end(t, run.string()));  // no file yet
  put(run / "consolidated.restart", "x");
  const auto set_written = [&](double when) {
    const auto sec = static_cast<time_t>(std::floor(when));
    const long nsec = std::lround((when - std::floor(when)) * 1e9);
    const struct timespec times[2] = {{sec, nsec}, {sec, nsec}};
    ASSERT_EQ(::utimensat(AT_FDCWD, (run / "consolidated.restart").c_str(), times, 0), 0);
  };
  set_written(start - 50.0);  // an earlier attempt's file: not this attempt's consolidation
  EXPECT_FALSE(consolidation_end(t, run.string()));
  set_written(start + 2.5);
  const auto end = consolidation_end(t, run.string());
  ASSERT_TRUE(end);
  EXPECT_NEAR(*end - start, 2.5, 1e-6);
  settle_attempt(t, 7.5, Stage::shear, end);
  EXPECT_EQ(t.consolidate_s.text(), "2.500");
  EXPECT_EQ(t.shear_s.text(), "6.000");  // 1 + 7.5 − 2.5
}

TEST(CaseTiming, StepsStageAndTargetFromTheRunsCsvs) {
  const fdem::test::TempDir tmp("case_steps");
  const fs::path c = tmp.path;
  CaseTiming t;
  count_steps(t, c.string());  // no run yet
  EXPECT_EQ(t.consolidate_steps, 0);
  EXPECT_EQ(t.shear_steps, 0);
  EXPECT_EQ(run_stage((c / "run").string()), Stage::consolidate);
  EXPECT_FALSE(final_axial_strain(c.string()).has_value());
  put(c / "run" / "consolidation.csv.part", "step,p\n0,0\n100,5e5\n");
  put(c / "run" / "shear.csv", std::string(kHeader));
  EXPECT_EQ(run_stage((c / "run").string()), Stage::consolidate);  // header only
  put(c / "run" / "consolidation.csv", "step,p\n0,0\n100,5e5\n200,1e6\n");
  put(c / "run" / "shear.csv", std::string(kHeader) + shear_rows(1000, 1500, 1));
  EXPECT_EQ(run_stage((c / "run").string()), Stage::shear);
  count_steps(t, c.string());
  EXPECT_EQ(t.consolidate_steps, 200);
  EXPECT_EQ(t.shear_steps, 500);
  const auto eps = final_axial_strain(c.string());
  ASSERT_TRUE(eps.has_value());
  EXPECT_DOUBLE_EQ(*eps, 0.05);
  EXPECT_TRUE(reached_target(eps, 0.05));
  EXPECT_TRUE(reached_target(0.04996, 0.05));
  EXPECT_FALSE(reached_target(0.0499, 0.05));
  EXPECT_FALSE(reached_target(std::nullopt, 0.05));
}

TEST(CaseTiming, ProgressLineAsTheRunnerPrintsIt) {
  ProgressPoll p;
  p.name = "d3_0.12";
  p.step = 100;
  p.dt = 10;
  p.target = 0.3;
  EXPECT_EQ(progress_line(p), "[d3_0.12] consolidate step       100        0 steps/s");
  p.prev_step = 50;
  EXPECT_EQ(progress_line(p), "[d3_0.12] consolidate step       100        5 steps/s");
  p.stage = Stage::shear;
  p.step = 20100;
  p.prev_step = 10100;
  p.eps = 0.1;
  EXPECT_EQ(progress_line(p), "[d3_0.12] shear       step     20100     1000 steps/s  eps_a 0.1000 / 0.300");
  // 0.05 of strain in 1000 s: 0.2 more take 4000 s = 1 h 06 min.
  p.prev_eps = 0.05;
  p.t = 5000;
  p.t_prev_eps = 4000;
  EXPECT_EQ(progress_line(p),
            "[d3_0.12] shear       step     20100     1000 steps/s  eps_a 0.1000 / 0.300  ETA 1h06m");
  p.q_over_p = 0.4567;
  EXPECT_EQ(progress_line(p),
            "[d3_0.12] shear       step     20100     1000 steps/s  eps_a 0.1000 / 0.300  q/p 0.457  ETA 1h06m");
  p.stage = Stage::consolidate;
  p.p = 9.1e5;
  p.stress_error = 0.0912;
  EXPECT_EQ(progress_line(p), "[d3_0.12] consolidate step     20100     1000 steps/s  p 9.1e+05 Pa  stress error 0.0912");
}

TEST(SolverLog, NewFdemMessagesSinceTheLastReadCompleteLinesOnly) {
  const fdem::test::TempDir tmp("case_messages");
  const fs::path d = tmp.path;
  const std::string log = (d / "log").string();
  std::uintmax_t offset = 0;
  EXPECT_TRUE(new_fdem_messages(log, offset).empty());  // no log yet
  put(log, "LIGGGHTS\nfdem: settings checked\nrun 0\nfdem: critical time");
  EXPECT_EQ(new_fdem_messages(log, offset), std::vector<std::string>{"fdem: settings checked"});
  EXPECT_TRUE(new_fdem_messages(log, offset).empty());  // the half-written line waits
  put(log, "LIGGGHTS\nfdem: settings checked\nrun 0\nfdem: critical time step 1 s\nfdem: consolidated\n");
  EXPECT_EQ(new_fdem_messages(log, offset),
            (std::vector<std::string>{"fdem: critical time step 1 s", "fdem: consolidated"}));
}

TEST(CaseTiming, MonitorPollsAddTheirIntervalToTheRunsStage) {
  const fdem::test::TempDir tmp("case_monitor");
  const fs::path c = tmp.path;
  const fs::path run = c / "run";
  put(run / "consolidation.csv.part", "step,p\n0,0\n100,5e5\n");
  MonitorState s;
  s.name = "x";
  s.target = 0.05;
  s.t_prev = s.t_prev_eps = 100;
  EXPECT_EQ(monitor_poll(s, c.string(), run.string(), 102),
            "[x] consolidate step       100        0 steps/s  p 5e+05 Pa");
  EXPECT_EQ(read_timing(c.string()).consolidate_s.text(), "2.000");
  put(run / "shear.csv.part", std::string(kHeader) + shear_rows(1000, 1100, 1) + "1110,0.0");  // being written
  EXPECT_EQ(monitor_poll(s, c.string(), run.string(), 103),
            "[x] shear       step      1100     1000 steps/s  eps_a 0.0100 / 0.050");
  put(run / "shear.csv.part", std::string(kHeader) + shear_rows(1000, 1200, 1));
  EXPECT_EQ(monitor_poll(s, c.string(), run.string(), 104),
            "[x] shear       step      1200      100 steps/s  eps_a 0.0200 / 0.050  ETA 0h00m");
  const CaseTiming t = read_timing(c.string());
  EXPECT_EQ(t.consolidate_s.text(), "2.000");
  EXPECT_EQ(t.shear_s.text(), "2.000");
}

// --- the solver's log and restart files ------------------------------------------------

TEST(SolverLog, TimeStepFromTheLineInFdemSetupPrints) {
  const std::string log =
      "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0)\n"
      "print \"fdem: critical time step ${dtcrit} s, time step ${dt_run} s (dt_safety ${dt_safety})\"\n"
      "fdem: critical time step 1.58865603262977e-05 s, time step 3.17731206525954e-06 s (dt_safety 0.2)\n"
      "fdem: critical time step 1 s, time step 2 s (dt_safety 0.2)\n";
  const auto t = find_time_step(log, "log");
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->text, "3.17731206525954e-06");
  EXPECT_DOUBLE_EQ(t->value, 3.17731206525954e-06);
  EXPECT_EQ(t->line, 3);
  // A log without it (the run died before in.fdem_setup printed it).
  EXPECT_FALSE(find_time_step("LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0)\nERROR: lost atoms\n", "log"));
  EXPECT_FALSE(find_time_step("", "log"));
  const std::string e = error_of(
      [] { find_time_step("x\nfdem: critical time step 1e-5 s, time step abc s (dt_safety 0.2)\n", "a/log"); });
  EXPECT_NE(e.find("a/log:2: time step 'abc' is not a positive number"), std::string::npos) << e;

  const fdem::test::TempDir tmp("case_log");
  const fs::path d = tmp.path;
  put(d / "with", log);
  put(d / "without", "ERROR: lost atoms\n");
  EXPECT_EQ(time_step_from_log((d / "with").string()).text, "3.17731206525954e-06");
  EXPECT_NE(error_of([&] { time_step_from_log((d / "without").string()); })
                .find((d / "without").string() + ": no time step"),
            std::string::npos);
  EXPECT_NE(error_of([&] { time_step_from_log((d / "missing").string()); }).find("cannot open"), std::string::npos);
}

TEST(SolverLog, NewestRestartOfAnyAttemptElseTheConsolidatedOne) {
  const fdem::test::TempDir tmp("case_restart");
  const fs::path c = tmp.path;
  EXPECT_EQ(newest_restart(c.string()), "");
  put(c / "run" / "consolidation.csv", "step\n");
  EXPECT_EQ(newest_restart(c.string()), "");
  put(c / "run" / "consolidated.restart", "0");
  EXPECT_EQ(newest_restart(c.string()), (c / "run" / "consolidated.restart").string());
  put(c / "run" / "shear.1200.restart", "20");
  put(c / "run" / "shear.950.restart", "x");
  EXPECT_EQ(newest_restart(c.string()), (c / "run" / "shear.1200.restart").string());
  put(c / "resume2" / "shear.1350.restart", "35");
  put(c / "resume2" / "shear.1400.restart.tmp", "partial");  // killed while writing: never
  put(c / "resume2" / "shear.last.restart", "?");
  put(c / "run.interrupted1" / "shear.9999.restart", "old run");  // not an attempt in use
  EXPECT_EQ(newest_restart(c.string()), (c / "resume2" / "shear.1350.restart").string());
  // The same step in a later attempt: the later one (resume10 after resume2, numerically).
  put(c / "resume10" / "shear.1350.restart", "35");
  EXPECT_EQ(newest_restart(c.string()), (c / "resume10" / "shear.1350.restart").string());
}

// The integrator line fdem/integrator prints, and the newest attempt that has one.
TEST(SolverLog, IntegratorOfTheNewestAttemptThatReportsOne) {
  EXPECT_EQ(integrator_in_log("LIGGGHTS\nfdem/integrator: rigid2d (auto requested)\nrun 0\n"), "rigid2d");
  EXPECT_EQ(integrator_in_log("fdem/integrator: spheres (spheres requested)\n"), "spheres");
  // The echo of the command itself is not the answer.
  EXPECT_EQ(integrator_in_log("fdem/integrator ${integrator} packing out/p\n"), "");
  EXPECT_EQ(integrator_in_log(""), "");
  const fdem::test::TempDir tmp("case_integrator");
  const fs::path c = tmp.path;
  EXPECT_EQ(case_integrator(c.string()), "");  // not run yet
  put(c / "liggghts.log.attempt1", "LIGGGHTS (Version 3.8.0)\nrun 1000\n");
  EXPECT_EQ(case_integrator(c.string()), "");  // no attempt reports one
  put(c / "liggghts.log.attempt1", "fdem/integrator: multisphere (auto requested)\n");
  put(c / "liggghts.log.attempt2", "fdem/integrator: multisphere (auto requested)\nrun\n");
  put(c / "liggghts.log.attempt3", "killed before the command\n");
  EXPECT_EQ(case_integrator(c.string()), "multisphere");
}

TEST(CaseJson, IntegratorIsWrittenOnceKnownAndReadBack) {
  CaseRecord r = parse_case_json(kCaseJson, "case.json");
  EXPECT_EQ(r.integrator, "");  // a case.json from before the field
  r.integrator = "rigid2d";
  const std::string text = format_case_json(r);
  EXPECT_NE(text.find("  \"integrator\": \"rigid2d\", \"attempts\": 1,\n"), std::string::npos) << text;
  EXPECT_EQ(parse_case_json(text, "case.json").integrator, "rigid2d");
  EXPECT_EQ(format_case_json(parse_case_json(text, "case.json")), text);
}

TEST(CaseJson, DtSafetyIsRecordedAndAnotherTimeStepIsAnotherRun) {
  CaseRecord r = parse_case_json(kCaseJson, "case.json");
  EXPECT_FALSE(r.dt_safety.has_value());  // a case.json from before the field
  r.integrator = "rigid2d";
  r.dt_safety = JsonNumber::parse("0.35", "dt_safety");
  const std::string text = format_case_json(r);
  EXPECT_NE(text.find("  \"integrator\": \"rigid2d\", \"dt_safety\": 0.35, \"attempts\": 1,\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(parse_case_json(text, "case.json").dt_safety->text(), "0.35");
  EXPECT_EQ(format_case_json(parse_case_json(text, "case.json")), text);

  const fdem::test::TempDir tmp("case_same_dt");
  const fs::path c = tmp.path / "d3_0.12_seed2";
  fs::create_directories(c);
  put(c / "DONE", "x\n");
  CaseIdentity want{0.12, 2, 2000, 0.3, 1, 1.00117};
  std::string why;
  put(c / "case.json", text);
  EXPECT_TRUE(is_same_finished_case(c.string(), want, &why)) << why;  // no factor asked: any
  want.dt_safety = 0.35;
  EXPECT_TRUE(is_same_finished_case(c.string(), want, &why)) << why;
  want.dt_safety = 0.2;
  EXPECT_FALSE(is_same_finished_case(c.string(), want, &why));
  EXPECT_NE(why.find("dt_safety 0.35 != 0.2"), std::string::npos) << why;
  // Without the field: a case of the factor every earlier case ran at.
  put(c / "case.json", kCaseJson);
  EXPECT_TRUE(is_same_finished_case(c.string(), want, &why)) << why;
  want.dt_safety = 0.35;
  EXPECT_FALSE(is_same_finished_case(c.string(), want, &why));
  EXPECT_NE(why.find("dt_safety 0.2 != 0.35"), std::string::npos) << why;
}

// --- the fdem_case executable -----------------------------------------------------------

namespace {

struct ToolRun {
  int status = -1;
  std::string out, err;
};

ToolRun fdem_case(const fs::path& dir, const std::string& args) {
  const std::string cmd = fmt::format("'{}' {} > '{}/out' 2> '{}/err'", FDEM_CASE_EXE, args, dir.string(), dir.string());
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

}  // namespace

TEST(CaseTool, SubcommandsWriteFilesAndAnswerWithTheirStatus) {
  const fdem::test::TempDir tmp("case_exe");
  const fs::path d = tmp.path;
  const fs::path c = d / "case";
  fs::create_directories(c);
  EXPECT_EQ(fdem_case(d, fmt::format("stage-times new-attempt '{}'", c.string())).out, "1\n");
  EXPECT_EQ(fdem_case(d, fmt::format("stage-times new-attempt '{}'", c.string())).out, "2\n");
  ToolRun r = fdem_case(d, fmt::format("write-case-json '{}' --name d3_0.12 --d3 0.12 --seed 1 --reference - "
                                   "--n-grains 2000 --ranks 2 --strain-rate 1.00117 --rate-factor 1 "
                                   "--target-strain 0.30 --inertial-target 6.7e-4 --status running",
                                   c.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  const CaseRecord rec = read_case_json((c / "case.json").string());
  EXPECT_EQ(rec.timing.attempts, 2);
  EXPECT_EQ(rec.reference, "");
  EXPECT_EQ(rec.target_strain.text(), "0.30");
  r = fdem_case(d, fmt::format("write-case-json '{}' --name x --d3 0.12 --seed 1 --n-grains 2000 --ranks 2 "
                               "--strain-rate inf --rate-factor 1 --target-strain 0.3 --inertial-target 1 "
                               "--status running",
                               c.string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--strain-rate: 'inf' is not a number"), std::string::npos) << r.err;
  EXPECT_EQ(read_case_json((c / "case.json").string()).name, "d3_0.12");  // untouched
  EXPECT_EQ(rec.integrator, "");  // no solver log yet
  // Once the solver has run, write-case-json takes the integrator from its log.
  put(c / "liggghts.log.attempt1", "fdem/integrator: rigid2d (auto requested)\n");
  r = fdem_case(d, fmt::format("write-case-json '{}' --name d3_0.12 --d3 0.12 --seed 1 --reference - "
                               "--n-grains 2000 --ranks 2 --strain-rate 1.00117 --rate-factor 1 "
                               "--target-strain 0.30 --inertial-target 6.7e-4 --status done",
                               c.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_case_json((c / "case.json").string()).integrator, "rigid2d");
  fs::remove(c / "liggghts.log.attempt1");

  // merge-csv: the merged curve, or the refusal with file:line and nothing written.
  put(d / "a.csv", std::string(kHeader) + shear_rows(1000, 1050, 1));
  put(d / "b.csv", std::string(kHeader) + shear_rows(1030, 1080, 2));
  put(d / "bad.csv", "step,eps_a\n1030,0\n");
  r = fdem_case(d, fmt::format("merge-csv --out '{0}/m.csv' '{0}/a.csv' '{0}/b.csv'", d.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(d / "m.csv"), std::string(kHeader) + shear_rows(1000, 1020, 1) + shear_rows(1030, 1080, 2));
  r = fdem_case(d, fmt::format("merge-csv --out '{0}/n.csv' '{0}/a.csv' '{0}/bad.csv'", d.string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find((d / "bad.csv").string() + ":1: header"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "n.csv"));

  // time-step: the step, or status 1 and why.
  put(d / "log", "fdem: critical time step 1e-05 s, time step 2e-06 s (dt_safety 0.2)\n");
  put(d / "nolog", "ERROR\n");
  r = fdem_case(d, fmt::format("time-step '{}/log'", d.string()));
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "2e-06\n");
  r = fdem_case(d, fmt::format("time-step '{}/nolog'", d.string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("no time step"), std::string::npos) << r.err;

  // check-target, count-steps, summary on a finished run.
  put(c / "run" / "consolidation.csv", "step,p\n0,0\n200,1e6\n");
  put(c / "run" / "shear.csv", std::string(kHeader) + shear_rows(1000, 1500, 1));
  r = fdem_case(d, fmt::format("check-target '{}' --target 0.05", c.string()));
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "0.05\n");
  EXPECT_EQ(fdem_case(d, fmt::format("check-target '{}' --target 0.3", c.string())).status, 1);
  ASSERT_EQ(fdem_case(d, fmt::format("stage-times count-steps '{}'", c.string())).status, 0);
  EXPECT_EQ(fdem_case(d, fmt::format("stage-times summary '{}'", c.string())).out,
            "consolidate 0s / 200 steps, shear 0s / 500 steps\n");
  // solver-end without solver-start is an error, not a silent zero.
  r = fdem_case(d, fmt::format("stage-times solver-end '{0}' --run '{0}/run'", c.string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no solver-start"), std::string::npos) << r.err;

  // resume-point prints nothing when there is no restart; same-case answers 1 for another run.
  r = fdem_case(d, fmt::format("resume-point '{}' --name x", c.string()));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  put(c / "DONE", "x\n");
  const std::string same = "same-case '{}' --d3 0.12 --seed {} --n-grains 2000 --target-strain 0.3 "
                           "--rate-factor 1 --strain-rate 1.00117";
  EXPECT_EQ(fdem_case(d, fmt::format(same, c.string(), 1)).status, 0);
  EXPECT_EQ(fdem_case(d, fmt::format(same, c.string(), 2)).status, 1);
  EXPECT_EQ(fdem_case(d, fmt::format(same + " --dt-safety 0.2", c.string(), 1)).status, 0);
  EXPECT_EQ(fdem_case(d, fmt::format(same + " --dt-safety 0.35", c.string(), 1)).status, 1);
}
