#pragma once
// The writer of fourier_gen's numeric CSV files; they are read by core/csv_table.h.
#include <string>
#include <vector>

namespace fdem {

// Writes atomically; numbers in the shortest form that reads back exactly, so the bytes
// depend only on the values. Throws std::invalid_argument if a row's length differs
// from the header's.
void write_csv(const std::string& path, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& rows);

}  // namespace fdem
