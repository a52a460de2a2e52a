#include "postproc/study/case_csv.h"

#include "core/atomic_file.h"
#include "core/csv_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fdem::study {
namespace fs = std::filesystem;
namespace {

bool non_empty_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && fs::file_size(p, ec) > 0 && !ec;
}


std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? "," : "") + v[i];
  return out;
}

// k of a folder named resume<k>, or -1.
long resume_index(const std::string& name) {
  if (name.rfind("resume", 0) != 0 || name.size() == 6 || name.size() > 15) return -1;
  for (std::size_t i = 6; i < name.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return -1;
  return std::stol(name.substr(6));
}

}  // namespace

std::string live_csv(const std::string& path) {
  if (non_empty_file(path)) return path;
  if (non_empty_file(path + ".part")) return path + ".part";
  return path;
}

CsvRows read_csv_rows(const std::string& path) {
  const std::string text = read_text_file(path);
  CsvRows t;
  t.path = path;
  std::vector<std::string> names;
  std::size_t step_col = 0;
  for (CsvLineCursor c(text); c.next();) {
    const std::string_view line = c.line;
    const int line_no = c.line_no;
    const bool complete = c.complete;
    if (line.find_first_not_of(" \t") == std::string_view::npos || line[0] == '#') continue;
    const auto fields = split_csv_fields(line);
    if (names.empty()) {
      names = fields;
      const auto it = std::find(names.begin(), names.end(), "step");
      if (it == names.end())
        throw std::runtime_error(
            fmt::format("{}:{}: no column 'step' in the header '{}'", path, line_no, line));
      step_col = static_cast<std::size_t>(it - names.begin());
      t.header = std::string(line);
      t.header_line = line_no;
      continue;
    }
    std::string error;
    double step = 0;
    if (fields.size() != names.size()) {
      error = fmt::format("{}:{}: {} fields, header has {}", path, line_no, fields.size(),
                          names.size());
    } else {
      for (std::size_t j = 0; j < fields.size() && error.empty(); ++j) {
        double v = 0;
        if (!parse_csv_number(fields[j], v, true))
          error = fmt::format("{}:{}: column '{}': '{}' is not a number", path, line_no,
                              names[j], fields[j]);
        else if (j == step_col)
          step = v;
      }
      if (error.empty() && step != step)
        error = fmt::format("{}:{}: column 'step' is empty", path, line_no);
    }
    if (!error.empty()) {
      if (!complete) break;  // the run was stopped while writing this line
      throw std::runtime_error(error);
    }
    t.rows.push_back({std::string(line), step, line_no});
  }
  if (names.empty()) throw std::runtime_error(fmt::format("{}: no header line", path));
  return t;
}

std::string merge_csv_parts(const std::vector<std::string>& parts) {
  if (parts.empty()) throw std::runtime_error("merge of CSV files: no file given");
  std::vector<CsvRows> files;
  for (const auto& p : parts) files.push_back(read_csv_rows(p));
  const auto names = split_csv_fields(files.front().header);
  std::vector<const CsvRows::Row*> kept;
  for (const auto& f : files) {
    if (split_csv_fields(f.header) != names)
      throw std::runtime_error(fmt::format(
          "{}:{}: header '{}' differs from '{}' of {}: not parts of the same run", f.path,
          f.header_line, join(split_csv_fields(f.header)), join(names), files.front().path));
    for (const auto& r : f.rows) {
      while (!kept.empty() && kept.back()->step >= r.step) kept.pop_back();
      kept.push_back(&r);
    }
  }
  std::string out = files.front().header + "\n";
  for (const auto* r : kept) out += r->text + "\n";
  return out;
}

void merge_csv_files(const std::vector<std::string>& parts, const std::string& out) {
  const std::string text = merge_csv_parts(parts);
  write_file_atomically(out, [&](std::ostream& os) { os << text; });
}

std::vector<std::string> case_shear_parts(const std::string& case_dir) {
  std::vector<std::pair<long, std::string>> resumed;
  std::error_code ec;
  if (fs::is_directory(case_dir, ec))
    for (const auto& e : fs::directory_iterator(case_dir)) {
      const long k = resume_index(e.path().filename().string());
      if (k < 0 || !e.is_directory()) continue;
      const std::string csv = live_csv((e.path() / "shear.csv").string());
      if (non_empty_file(csv)) resumed.emplace_back(k, csv);
    }
  if (resumed.empty()) return {};
  std::sort(resumed.begin(), resumed.end());
  std::vector<std::string> parts;
  const fs::path first = fs::path(case_dir) / "run" / "shear.attempt1.csv";
  if (fs::exists(first)) parts.push_back(first.string());
  for (const auto& r : resumed) parts.push_back(r.second);
  return parts;
}

bool merge_case_attempts(const std::string& case_dir) {
  if (case_shear_parts(case_dir).empty()) return false;
  const fs::path run = fs::path(case_dir) / "run";
  const fs::path first = run / "shear.attempt1.csv";
  const std::string live = live_csv((run / "shear.csv").string());
  if (!fs::exists(first) && non_empty_file(live)) {
    // A copy with the original's time (as cp -p), so the first attempt's file says when it ended.
    write_file_atomically(first.string(), [&](std::ostream& os) { os << read_text_file(live); });
    fs::last_write_time(first, fs::last_write_time(live));
  }
  merge_csv_files(case_shear_parts(case_dir), (run / "shear.csv").string());
  return true;
}

}  // namespace fdem::study
