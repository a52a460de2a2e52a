#pragma once
// The test folders: each test writes its files into a folder of its own, so that tests
// CTest runs in parallel never meet.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace fdem::test {

// A unique empty folder under the system temp dir, removed when the object dies.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag) {
    path = std::filesystem::temp_directory_path() /
           ("fdem_" + tag + "_" + std::to_string(getpid()) + "_" + std::to_string(std::rand()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

}  // namespace fdem::test
