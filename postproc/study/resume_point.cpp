#include "postproc/study/resume_point.h"

#include "postproc/study/child_process.h"
#include "postproc/study/runner_output.h"
#include "postproc/study/solver_log.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace fdem::study {
namespace fs = std::filesystem;
namespace {

// The first word of `sha256sum FILE`'s output (a child process: the checksum the seal's
// format names, docs/fix_fdem_restart.md).
std::string sha256sum(const std::string& file) {
  int status = 0;
  const std::string text = child_stdout({"sha256sum", file}, status);
  if (status != 0) throw std::runtime_error(fmt::format("sha256sum {} failed", file));
  return text.substr(0, text.find(' '));
}

// The value of the seal line "KEY VALUE" ("" if it has none).
std::string seal_value(const std::string& seal, const std::string& key) {
  std::ifstream in(seal);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key + " ", 0) == 0) return line.substr(key.size() + 1);
  return "";
}

}  // namespace

std::string restart_problem(const std::string& file) {
  const std::string seal = file + ".sum";
  if (!fs::exists(seal)) return fmt::format("it has no seal {}", seal);
  const std::string size = seal_value(seal, "size");
  const std::string have = std::to_string(fs::file_size(file));
  if (have != size) return fmt::format("it is {} bytes, its seal records {}", have, size.empty() ? "none" : size);
  if (sha256sum(file) != seal_value(seal, "sha256"))
    return "its SHA-256 is not the one its seal records: its contents were changed";
  return "";
}

ResumePoint find_resume_point(const std::string& case_dir) {
  ResumePoint r;
  std::vector<fs::path> attempt_dirs;
  for (const auto& e : fs::directory_iterator(case_dir)) {
    const std::string n = e.path().filename().string();
    if (e.is_directory() && (n == "run" || n.rfind("resume", 0) == 0)) attempt_dirs.push_back(e.path());
  }
  std::sort(attempt_dirs.begin(), attempt_dirs.end());
  for (const auto& d : attempt_dirs) {
    std::vector<fs::path> partial;
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string n = e.path().filename().string();
      const auto ends = [&](const std::string& tail) {
        return n.size() > tail.size() && n.compare(n.size() - tail.size(), tail.size(), tail) == 0;
      };
      if (ends(".restart.tmp") || ends(".restart.sum.tmp")) partial.push_back(e.path());
    }
    std::sort(partial.begin(), partial.end());
    for (const auto& p : partial) {
      fs::remove(p);
      r.removed.push_back(p.string());
    }
  }
  while (!(r.restart = newest_restart(case_dir)).empty()) {
    const std::string problem = restart_problem(r.restart);
    if (problem.empty()) break;
    fs::rename(r.restart, r.restart + ".rejected");
    if (fs::exists(r.restart + ".sum")) fs::rename(r.restart + ".sum", r.restart + ".sum.rejected");
    r.rejected.push_back({r.restart, problem});
  }
  return r;
}

std::string resume_point_said(const std::string& case_dir, const std::string& name) {
  const ResumePoint r = find_resume_point(case_dir);
  for (const auto& f : r.removed)
    warn(fmt::format("[{}] removing the incomplete restart file {} (killed while writing it)", name, f));
  for (const auto& x : r.rejected) {
    warn(fmt::format("[{}] {} fails its integrity check ({}): set aside as {}.rejected, falling back to the "
                     "previous restart file", name, x.file, x.problem, x.file));
    std::ofstream(case_dir + "/attempts.log", std::ios::app)
        << fmt::format("{} rejected {}: {}; set aside as {}.rejected\n", utc_stamp(), x.file, x.problem, x.file);
  }
  return r.restart;
}

}  // namespace fdem::study
