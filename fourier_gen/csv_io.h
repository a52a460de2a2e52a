#pragma once
// Small numeric CSV helpers shared by every fourier_gen stage: a header line of column
// names, then rows of numbers separated by commas. '#' lines and blank lines are skipped.
#include <string>
#include <vector>

namespace fdem {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;  // each row has header.size() values
  std::vector<int> lines;                  // the file's line number of each row (1-based)
  // Index of a column; throws std::runtime_error naming `source` if it is absent.
  std::size_t column(const std::string& name, const std::string& source = "CSV") const;
};

// Throws std::runtime_error "file:line: ..." for a missing file, a missing required
// column, a row with the wrong number of fields, or a field that is not a finite number.
CsvTable read_csv(const std::string& path, const std::vector<std::string>& required = {});

// Writes atomically; numbers in the shortest form that reads back exactly, so the bytes
// depend only on the values. Throws std::invalid_argument if a row's length differs
// from the header's.
void write_csv(const std::string& path, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& rows);

}  // namespace fdem
