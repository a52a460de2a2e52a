#include "fourier_gen/csv_io.h"

#include <stdexcept>

#include <fmt/format.h>

#include "core/atomic_file.h"

namespace fdem {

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
