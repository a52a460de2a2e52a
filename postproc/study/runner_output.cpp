#include "postproc/study/runner_output.h"

#include <cstdio>
#include <ctime>

namespace fdem::study {

void say(const std::string& line) {
  std::fputs((line + "\n").c_str(), stdout);
  std::fflush(stdout);
}

void warn(const std::string& line) { std::fputs((line + "\n").c_str(), stderr); }

std::string utc_stamp() {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return stamp;
}

}  // namespace fdem::study
