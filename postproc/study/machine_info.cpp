#include "postproc/study/machine_info.h"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <thread>

#include <sched.h>

namespace fdem::study {

std::string describe_cpuinfo(const std::string& cpuinfo_text) {
  std::istringstream in(cpuinfo_text);
  std::string line, model;
  int logical = 0;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    key.erase(key.find_last_not_of(" \t") + 1);
    std::string value = line.substr(colon + 1);
    value.erase(0, value.find_first_not_of(" \t"));
    if (key == "processor") ++logical;
    if (key == "model name" && model.empty()) model = value;
  }
  if (model.empty() && logical == 0) return "unknown CPU";
  return fmt::format("{} ({} logical CPUs)", model.empty() ? "unknown model" : model,
                     logical);
}

std::string describe_this_machine() {
  std::ifstream in("/proc/cpuinfo");
  std::stringstream ss;
  ss << in.rdbuf();
  cpu_set_t set;
  int usable = 0;
  if (sched_getaffinity(0, sizeof(set), &set) == 0) usable = CPU_COUNT(&set);
  if (usable <= 0) usable = static_cast<int>(std::thread::hardware_concurrency());
  return fmt::format("{}, nproc = {}", describe_cpuinfo(ss.str()), usable);
}

}  // namespace fdem::study
