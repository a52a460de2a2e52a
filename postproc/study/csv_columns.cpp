#include "postproc/study/csv_columns.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace fdem::study {

bool CsvColumns::has(const std::string& name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const std::vector<double>& CsvColumns::col(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw std::runtime_error(fmt::format("{}: no column '{}'", path, name));
  return values[static_cast<std::size_t>(it - names.begin())];
}

CsvColumns read_csv_columns(const std::string& path) {
  CsvReadOptions opt;
  opt.allow_non_finite = true;
  opt.drop_incomplete_last_line = true;
  const CsvTable t = read_csv_table(path, opt);
  CsvColumns c{path, t.header, std::vector<std::vector<double>>(t.header.size())};
  for (auto& v : c.values) v.reserve(t.rows.size());
  for (const auto& row : t.rows)
    for (std::size_t j = 0; j < row.size(); ++j) c.values[j].push_back(row[j]);
  return c;
}

}  // namespace fdem::study
