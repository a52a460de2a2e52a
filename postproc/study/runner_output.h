#pragma once
// The batch runner's lines: on stdout (flushed at once, since its children write there
// too) or stderr, and the UTC time stamps of attempts.log and DONE.
#include <string>

namespace fdem::study {

void say(const std::string& line);
void warn(const std::string& line);

// Now, as `date -u +%FT%TZ` prints it ("2026-12-24T06:30:00Z").
std::string utc_stamp();

}  // namespace fdem::study
