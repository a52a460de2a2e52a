// LD_PRELOAD library of PluginSettings.AnErrorMessageIsNotFollowedByFreedBytes: time()
// returns FDEM_FIXED_TIME (seconds), so that LIGGGHTS's srand(time(NULL)) is known.
#include <cstdlib>
#include <ctime>

extern "C" time_t time(time_t* t) {
  const char* v = std::getenv("FDEM_FIXED_TIME");
  const time_t now = v ? static_cast<time_t>(std::strtoll(v, nullptr, 10)) : 0;
  if (t) *t = now;
  return now;
}
