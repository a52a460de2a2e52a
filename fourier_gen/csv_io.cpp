#include "fourier_gen/csv_io.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "core/atomic_file.h"

namespace fdem {

namespace {
std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string f = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto b = f.find_first_not_of(" \t\r"), e = f.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? std::string() : f.substr(b, e - b + 1));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}
bool blank_or_comment(const std::string& line) {
  const auto b = line.find_first_not_of(" \t\r");
  return b == std::string::npos || line[b] == '#';
}
}  // namespace

std::size_t CsvTable::column(const std::string& name, const std::string& source) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw std::runtime_error(fmt::format("{}: no column '{}' in the header", source, name));
  return static_cast<std::size_t>(it - header.begin());
}

CsvTable read_csv(const std::string& path, const std::vector<std::string>& required) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open CSV file", path));
  CsvTable t;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (blank_or_comment(line)) continue;
    std::vector<std::string> f = split_fields(line);
    if (t.header.empty()) {
      t.header = std::move(f);
      for (const std::string& r : required)
        if (std::find(t.header.begin(), t.header.end(), r) == t.header.end())
          throw std::runtime_error(fmt::format("{}:{}: header lacks required column '{}'", path, lineno, r));
      continue;
    }
    if (f.size() != t.header.size())
      throw std::runtime_error(fmt::format("{}:{}: {} fields, the header has {}", path, lineno, f.size(), t.header.size()));
    std::vector<double> row(f.size());
    for (std::size_t k = 0; k < f.size(); ++k) {
      char* end = nullptr;
      errno = 0;
      row[k] = std::strtod(f[k].c_str(), &end);
      if (f[k].empty() || *end != '\0' || errno == ERANGE || !std::isfinite(row[k]))
        throw std::runtime_error(fmt::format("{}:{}: column '{}': '{}' is not a finite number", path, lineno, t.header[k], f[k]));
    }
    t.rows.push_back(std::move(row));
    t.lines.push_back(lineno);
  }
  if (t.header.empty()) throw std::runtime_error(fmt::format("{}: empty CSV file (no header)", path));
  return t;
}

void write_csv(const std::string& path, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& rows) {
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].size() != header.size())
      throw std::invalid_argument(fmt::format("{}: row {} has {} values, header has {}", path, i, rows[i].size(), header.size()));
  write_file_atomically(path, [&](std::ostream& out) {
    out << fmt::format("{}\n", fmt::join(header, ","));
    for (const auto& r : rows) out << fmt::format("{}\n", fmt::join(r, ","));
  });
}

}  // namespace fdem
