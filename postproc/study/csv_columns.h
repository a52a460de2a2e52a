#pragma once
// A numeric CSV held column by column, as the study's curve computations take it; read
// by the project's CSV reader (core/csv_table.h) with the solver output's policy.
#include "core/csv_table.h"

#include <string>
#include <vector>

namespace fdem::study {

struct CsvColumns {
  std::string path;                        // for error messages
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  // values[j] = column names[j]

  bool has(const std::string& name) const;
  // Throws std::runtime_error naming the file and column if it is absent.
  const std::vector<double>& col(const std::string& name) const;
  std::size_t rows() const { return values.empty() ? 0 : values.front().size(); }
};

// read_csv_table() with "nan"/"inf" allowed (an empty field is NaN) and an incomplete last
// line dropped (a file still being written by a run).
CsvColumns read_csv_columns(const std::string& path);

}  // namespace fdem::study
