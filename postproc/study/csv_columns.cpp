#include "postproc/study/csv_columns.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fdem::study {

std::vector<std::string> split_csv_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream ss(line);
  while (std::getline(ss, field, ',')) {
    field.erase(0, field.find_first_not_of(" \t\r"));
    field.erase(field.find_last_not_of(" \t\r") + 1);
    out.push_back(field);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

bool parse_csv_number(const std::string& s, double& v) {
  if (s.empty()) {
    v = std::nan("");
    return true;
  }
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

bool CsvColumns::has(const std::string& name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const std::vector<double>& CsvColumns::col(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw std::runtime_error(fmt::format("{}: no column '{}'", path, name));
  return values[static_cast<std::size_t>(it - names.begin())];
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot open {}", path));
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

bool CsvLineCursor::next() {
  if (pos_ >= text_.size()) return false;
  const std::size_t nl = text_.find('\n', pos_);
  complete = nl != std::string::npos;
  line = text_.substr(pos_, complete ? nl - pos_ : std::string::npos);
  pos_ = complete ? nl + 1 : text_.size();
  ++line_no;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

CsvColumns read_csv_columns(const std::string& path) {
  const std::string text = read_text_file(path);
  CsvColumns t;
  t.path = path;
  for (CsvLineCursor c(text); c.next();) {
    const std::string& line = c.line;
    const int line_no = c.line_no;
    const bool complete = c.complete;
    if (line.empty() || line[0] == '#') continue;
    const auto fields = split_csv_fields(line);
    if (t.names.empty()) {
      t.names = fields;
      t.values.assign(fields.size(), {});
      continue;
    }
    std::vector<double> row(fields.size());
    bool ok = fields.size() == t.names.size();
    std::size_t bad = fields.size();
    for (std::size_t j = 0; ok && j < fields.size(); ++j)
      if (!parse_csv_number(fields[j], row[j])) {
        ok = false;
        bad = j;
      }
    if (!ok) {
      if (!complete) break;  // the run is still appending this line
      if (bad < fields.size())
        throw std::runtime_error(fmt::format("{}:{}: column '{}': '{}' is not a number",
                                             path, line_no, t.names[bad], fields[bad]));
      throw std::runtime_error(fmt::format("{}:{}: {} fields, header has {}", path,
                                           line_no, fields.size(), t.names.size()));
    }
    for (std::size_t j = 0; j < row.size(); ++j) t.values[j].push_back(row[j]);
  }
  if (t.names.empty()) throw std::runtime_error(fmt::format("{}: no header line", path));
  return t;
}

}  // namespace fdem::study
