#include "core/atomic_file.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <unistd.h>

namespace fdem {

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  // The pid keeps concurrent writers of the same path (parallel tests) apart.
  const std::string tmp = fmt::format("{}.tmp{}", path, static_cast<long>(getpid()));
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", tmp));
    write(out);
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("{}: write failed (disk full?)", tmp));
    out.close();
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw std::runtime_error(fmt::format("{}: cannot rename temporary file onto it", path));
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

}  // namespace fdem
