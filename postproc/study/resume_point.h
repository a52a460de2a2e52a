#pragma once
// The restart file an interrupted case resumes from, checked (docs/fix_fdem_restart.md,
// "Integrity"): a FILE.tmp left by a run killed while writing it is removed, and only a
// restart file that is the one its run completed counts, i.e. one whose seal FILE.sum
// records its size and SHA-256 (liggghts_plugin/restart_seal.h writes it). One that
// fails is set aside as FILE.rejected (its seal as FILE.sum.rejected) and the previous
// one is taken.
#include <string>
#include <vector>

namespace fdem::study {

// What is wrong with restart file `file` against its seal, in a few words ("it has no seal
// FILE.sum", "it is N bytes, its seal records M", "its SHA-256 is not the one its seal
// records: its contents were changed"); "" if it is intact. The SHA-256 is sha256sum's.
std::string restart_problem(const std::string& file);

struct ResumePoint {
  std::string restart;                 // "" : none left, the case starts again
  std::vector<std::string> removed;    // incomplete FILE.tmp files removed
  struct Rejected {
    std::string file, problem;
  };
  std::vector<Rejected> rejected;      // set aside as FILE.rejected, newest first
};

// Removes the incomplete restart files of CASE/run/ and CASE/resume<k>/, then sets aside
// newest restarts (newest_restart()) that fail restart_problem() until one passes.
ResumePoint find_resume_point(const std::string& case_dir);

// find_resume_point, saying in the runner's words on stderr what was removed or set
// aside (a rejection also in CASE/attempts.log, lines prefixed "[name]"); the restart to
// resume from ("" for none).
std::string resume_point_said(const std::string& case_dir, const std::string& name);

}  // namespace fdem::study
