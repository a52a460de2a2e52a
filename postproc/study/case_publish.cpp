#include "postproc/study/case_publish.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace fdem::study {
namespace fs = std::filesystem;
namespace {

void copy_into(const fs::path& from, const fs::path& to_dir) {
  std::error_code ec;
  if (!fs::is_regular_file(from)) throw std::runtime_error(fmt::format("{}: no such file", from.string()));
  fs::copy_file(from, to_dir / from.filename(), fs::copy_options::overwrite_existing, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot be copied to {} ({})", from.string(), to_dir.string(), ec.message()));
}

void fresh_dir(const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
}

}  // namespace

void publish_case(const std::string& case_dir, const std::string& dest) {
  const fs::path c(case_dir), d(dest);
  const fs::path tmp = d.parent_path() / fmt::format(".{}.partial", d.filename().string());
  fresh_dir(tmp);
  try {
    for (const char* f : {"run/shear.csv", "run/consolidation.csv", "case.json", "packing/packing.json", "DONE",
                          "attempts.log"})
      copy_into(c / f, tmp);
    if (fs::exists(c / "run" / "cycles.csv")) copy_into(c / "run" / "cycles.csv", tmp);
  } catch (...) {
    fs::remove_all(tmp);
    throw;
  }
  fs::remove_all(d);
  fs::rename(tmp, d);
}

void copy_committed_case(const std::string& src, const std::string& into) {
  const fs::path s(src), t(into);
  fs::create_directories(t / "run");
  copy_into(s / "case.json", t);
  for (const char* f : {"shear.csv", "consolidation.csv"}) copy_into(s / f, t / "run");
  if (fs::exists(s / "cycles.csv")) copy_into(s / "cycles.csv", t / "run");
  for (const char* f : {"consolidated_micro.csv", "attempts.log", "DONE"})
    if (fs::exists(s / f)) copy_into(s / f, t);
  if (!fs::exists(t / "DONE")) std::ofstream(t / "DONE") << "restored from " << src << "\n";
}

}  // namespace fdem::study
