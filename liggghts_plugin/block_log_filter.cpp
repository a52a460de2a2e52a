#include "liggghts_plugin/block_log_filter.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace fdem {

namespace {

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

bool is_number(const std::string& word) {
  std::istringstream in(word);
  double v;
  char rest;
  return (in >> v) && !(in >> rest);
}

}  // namespace

bool must_reach_main_log(std::string_view line) {
  for (std::string_view prefix : {"ERROR", "WARNING", "fdem:"})
    if (line.substr(0, prefix.size()) == prefix) return true;
  return false;
}

std::vector<std::string> BlockLogFilter::feed(std::string_view text) {
  std::vector<std::string> out;
  partial_.append(text);
  std::size_t start = 0;
  for (std::size_t nl; (nl = partial_.find('\n', start)) != std::string::npos; start = nl + 1)
    take(partial_.substr(start, nl - start), out);
  partial_.erase(0, start);
  return out;
}

void BlockLogFilter::take(const std::string& line, std::vector<std::string>& out) {
  if (must_reach_main_log(line)) {
    // A warning LIGGGHTS repeats at every thermo output would fill the main log.
    const bool warning = line.rfind("WARNING", 0) == 0;
    if (warning && std::find(warnings_seen_.begin(), warnings_seen_.end(), line) != warnings_seen_.end()) return;
    if (warning) warnings_seen_.push_back(line);
    out.push_back(line + "\n");
    return;
  }
  const auto w = words(line);
  if (w.empty()) return;
  if (w.front() == "Step") {
    header_ = line;
    row_.clear();
    return;
  }
  // A thermo row: as many numbers as the header has names.
  if (!header_.empty() && w.size() == words(header_).size() && std::all_of(w.begin(), w.end(), is_number))
    row_ = line;
}

}  // namespace fdem
