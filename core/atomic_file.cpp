#include "core/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fdem {

namespace fs = std::filesystem;

namespace {

const char* kind_of(mode_t m) {
  if (S_ISDIR(m)) return "folder";
  if (S_ISFIFO(m)) return "FIFO (named pipe)";
  if (S_ISCHR(m)) return "character device";
  if (S_ISBLK(m)) return "block device";
  if (S_ISSOCK(m)) return "socket";
  return "special file";
}

// The pid keeps concurrent writers of the same path (parallel tests) apart.
std::string temporary_name(const std::string& target, const std::string& suffix = "") {
  return fmt::format("{}.tmp{}{}", target, static_cast<long>(getpid()), suffix);
}

void rename_into_place(const std::string& tmp, const std::string& target, const std::string& path) {
  check_output_file(target);  // again, just before replacing it
  if (std::rename(tmp.c_str(), target.c_str()) != 0)
    throw std::runtime_error(
        fmt::format("{}: cannot rename the temporary file {} onto it: {}", path, tmp, std::strerror(errno)));
}

}  // namespace

void check_output_file(const std::string& path) {
  if (path.empty()) throw std::runtime_error("output file: empty path");
  fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) parent = ".";
  struct stat st {};
  if (stat(parent.c_str(), &st) != 0)
    throw std::runtime_error(fmt::format("{}: folder does not exist (it would hold the output {}); create it first",
                                         parent.string(), path));
  if (!S_ISDIR(st.st_mode))
    throw std::runtime_error(fmt::format("{}: is a {}, not a folder (it would hold the output {})", parent.string(),
                                         kind_of(st.st_mode), path));
  if (lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return;  // a new file
    throw std::runtime_error(fmt::format("{}: cannot inspect the output file: {}", path, std::strerror(errno)));
  }
  if (S_ISREG(st.st_mode)) return;
  if (S_ISLNK(st.st_mode)) {
    struct stat to {};
    if (stat(path.c_str(), &to) != 0)
      throw std::runtime_error(
          fmt::format("{}: is a dangling symbolic link; refusing to write the output through it", path));
    if (S_ISREG(to.st_mode)) return;
    std::error_code ec;
    const fs::path real = fs::canonical(path, ec);
    throw std::runtime_error(fmt::format(
        "{}: is a symbolic link to a {}{}, not to a regular file; refusing to replace it with the output", path,
        kind_of(to.st_mode), ec ? "" : " (" + real.string() + ")"));
  }
  throw std::runtime_error(fmt::format(
      "{}: exists and is a {}, not a regular file; refusing to replace it with the output", path,
      kind_of(st.st_mode)));
}

std::string output_file_target(const std::string& path) {
  check_output_file(path);
  struct stat st {};
  if (lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) return fs::canonical(path).string();
  return path;
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string target = output_file_target(path);
  const std::string tmp = temporary_name(target);
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error(fmt::format("{}: cannot create the temporary file {}: {}", path, tmp, std::strerror(errno)));
    write(out);
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("{}: write failed (disk full?)", tmp));
    out.close();
    rename_into_place(tmp, target, path);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

void write_file_atomically_via(const std::string& path, const std::function<void(const std::string& tmp)>& write,
                               const std::string& suffix) {
  const std::string target = output_file_target(path);
  const std::string tmp = temporary_name(target, suffix);
  try {
    std::remove(tmp.c_str());
    write(tmp);
    struct stat st {};
    if (stat(tmp.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
      throw std::runtime_error(fmt::format("{}: the writer produced no file {}", path, tmp));
    rename_into_place(tmp, target, path);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

void AtomicFileSet::add(const std::string& path, std::string text) {
  for (const auto& f : files_)
    if (f.first == path) throw std::logic_error(fmt::format("{}: staged twice for writing", path));
  files_.emplace_back(path, std::move(text));
}

void AtomicFileSet::commit() {
  std::vector<std::string> targets, tmps;
  try {
    for (const auto& f : files_) targets.push_back(output_file_target(f.first));
    for (std::size_t i = 0; i < files_.size(); ++i) {
      tmps.push_back(temporary_name(targets[i]));
      std::ofstream out(tmps.back(), std::ios::binary | std::ios::trunc);
      if (!out)
        throw std::runtime_error(fmt::format("{}: cannot create the temporary file {}: {}", files_[i].first,
                                             tmps.back(), std::strerror(errno)));
      out << files_[i].second;
      out.flush();
      if (!out) throw std::runtime_error(fmt::format("{}: write failed (disk full?)", tmps.back()));
    }
    for (std::size_t i = 0; i < files_.size(); ++i) {
      rename_into_place(tmps[i], targets[i], files_[i].first);
      tmps[i].clear();
    }
  } catch (...) {
    for (const std::string& t : tmps)
      if (!t.empty()) std::remove(t.c_str());
    throw;
  }
  files_.clear();
}

}  // namespace fdem
