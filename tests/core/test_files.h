#pragma once
// Whole files for the tests: read one byte for byte, write one in a single call
// (with temp_dir.h, the one copy of these helpers every test uses).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fdem::test {

// The bytes of the file at `path`, exactly; "" when it cannot be opened.
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Makes `text` the whole of the file at `path` (byte for byte); throws when it cannot.
inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace fdem::test
