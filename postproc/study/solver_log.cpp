#include "postproc/study/solver_log.h"

#include "core/csv_table.h"
#include "postproc/study/runner_output.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace fdem::study {
namespace fs = std::filesystem;
namespace {

bool all_digits(const std::string& s) {
  if (s.empty() || s.size() > 18) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// Attempt number of a case subfolder: run = 1, resume<k> = k, else -1.
long attempt_of(const std::string& folder) {
  if (folder == "run") return 1;
  if (folder.rfind("resume", 0) == 0 && all_digits(folder.substr(6))) return std::stol(folder.substr(6));
  return -1;
}

}  // namespace

std::optional<TimeStepLine> find_time_step(const std::string& log_text, const std::string& path) {
  static const std::regex re(R"(^fdem: critical time step .* s, time step ([^ ]*) s)");
  std::istringstream in(log_text);
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    std::smatch m;
    if (!std::regex_search(line, m, re)) continue;
    TimeStepLine t;
    t.text = m[1].str();
    t.line = line_no;
    char* end = nullptr;
    t.value = std::strtod(t.text.c_str(), &end);
    if (t.text.empty() || end != t.text.c_str() + t.text.size() || !std::isfinite(t.value) || t.value <= 0)
      throw std::runtime_error(
          fmt::format("{}:{}: time step '{}' is not a positive number", path, line_no, t.text));
    return t;
  }
  return std::nullopt;
}

TimeStepLine time_step_from_log(const std::string& path) {
  const auto t = find_time_step(read_text_file(path), path);
  if (!t)
    throw std::runtime_error(fmt::format(
        "{}: no time step (no line 'fdem: critical time step ... s, time step DT s')", path));
  return *t;
}

std::string newest_restart(const std::string& case_dir) {
  const fs::path dir(case_dir);
  std::string best;
  long long best_step = -1;
  long best_attempt = -1;
  std::error_code ec;
  if (fs::is_directory(dir, ec))
    for (const auto& sub : fs::directory_iterator(dir)) {
      const long attempt = attempt_of(sub.path().filename().string());
      if (attempt < 0 || !sub.is_directory()) continue;
      for (const auto& e : fs::directory_iterator(sub.path())) {
        const std::string f = e.path().filename().string();
        const std::string pre = "shear.", suf = ".restart";
        if (f.size() <= pre.size() + suf.size() || f.rfind(pre, 0) != 0 ||
            f.compare(f.size() - suf.size(), suf.size(), suf) != 0 || !e.is_regular_file())
          continue;
        const std::string step = f.substr(pre.size(), f.size() - pre.size() - suf.size());
        if (!all_digits(step)) continue;
        const long long s = std::stoll(step);
        if (s > best_step || (s == best_step && attempt > best_attempt)) {
          best_step = s;
          best_attempt = attempt;
          best = e.path().string();
        }
      }
    }
  if (!best.empty()) return best;
  const fs::path consolidated = dir / "run" / "consolidated.restart";
  if (fs::is_regular_file(consolidated, ec)) return consolidated.string();
  return "";
}

std::string integrator_in_log(const std::string& log_text) {
  static const std::regex line(R"((?:^|\n)fdem/integrator: ([a-z0-9]+) \()");
  std::string found;
  for (auto it = std::sregex_iterator(log_text.begin(), log_text.end(), line);
       it != std::sregex_iterator(); ++it)
    found = (*it)[1];
  return found;
}

std::string case_integrator(const std::string& case_dir) {
  const auto attempt_log = [&](int k) {
    return (fs::path(case_dir) / fmt::format("liggghts.log.attempt{}", k)).string();
  };
  int n = 0;
  while (fs::exists(attempt_log(n + 1))) ++n;
  if (n == 0) return "";
  // Newest attempt first: a resumed attempt continues with the integrator of the first.
  for (int k = n; k >= 1; --k)
    if (std::string chosen = integrator_in_log(read_text_file(attempt_log(k))); !chosen.empty())
      return chosen;
  return "";
}

std::vector<std::string> new_fdem_messages(const std::string& path, std::uintmax_t& offset) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  in.seekg(static_cast<std::streamoff>(offset));
  std::vector<std::string> out;
  std::string line;
  // Only complete lines: the solver may be half way through writing the last one.
  while (std::getline(in, line) && !in.eof()) {
    offset += line.size() + 1;
    if (line.rfind("fdem: ", 0) == 0) out.push_back(line);
  }
  return out;
}

std::vector<std::string> first_solver_error(const std::vector<std::string>& files) {
  for (const auto& f : files) {
    std::ifstream in(f);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) {
      if (!lines.empty() && (line.empty() || (line[0] != ' ' && line[0] != '\t'))) break;
      if (!lines.empty() || line.rfind("ERROR", 0) == 0) lines.push_back(line);
    }
    if (!lines.empty()) return lines;
  }
  return {};
}

void say_solver_failed(const std::string& case_dir, const std::string& name, int attempt, int exit_code) {
  const auto out = [&](const char* what) { return fmt::format("{}/{}.attempt{}", case_dir, what, attempt); };
  const auto err = first_solver_error({out("liggghts.log"), out("screen"), out("mpirun.log")});
  warn(fmt::format("[{}] solver failed (exit {}), see {}, {} and {}{}", name, exit_code, out("screen"),
                   out("mpirun.log"), out("liggghts.log"), err.empty() ? "" : ":"));
  for (const auto& line : err) warn(fmt::format("[{}]   {}", name, line));
}

}  // namespace fdem::study
