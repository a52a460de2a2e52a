#include "liggghts_plugin/style_timer.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace fdem {

namespace {

struct OpenScope {
  const char* style;
  double since;  // start of the part not yet booked
};

// LAMMPS runs styles on one thread per rank: plain statics suffice. The hooks run every
// step, so they book by the style's string constant (a handful of entries, searched
// linearly) and allocate nothing once every style has been seen.
std::vector<OpenScope>& open_scopes() {
  static std::vector<OpenScope> scopes;
  return scopes;
}
std::vector<std::pair<const char*, double>>& booked() {
  static std::vector<std::pair<const char*, double>> b;
  return b;
}
void book(const char* style, double seconds) {
  for (auto& [name, t] : booked())
    if (name == style) {
      t += seconds;
      return;
    }
  booked().emplace_back(style, seconds);
}
// Totals by style name, for the report.
std::map<std::string, double> totals() {
  std::map<std::string, double> t;
  for (const auto& [name, seconds] : booked()) t[name] += seconds;
  return t;
}

}  // namespace

ScopedStyleTime::ScopedStyleTime(const char* style) {
  const double now = MPI_Wtime();
  auto& scopes = open_scopes();
  if (!scopes.empty()) book(scopes.back().style, now - scopes.back().since);
  scopes.push_back({style, now});
}

ScopedStyleTime::~ScopedStyleTime() {
  const double now = MPI_Wtime();
  auto& scopes = open_scopes();
  book(scopes.back().style, now - scopes.back().since);
  scopes.pop_back();
  if (!scopes.empty()) scopes.back().since = now;
}

void report_style_times(MPI_Comm world, std::FILE* out) {
  int me = 0, nprocs = 1;
  MPI_Comm_rank(world, &me);
  MPI_Comm_size(world, &nprocs);
  // Ranks may have timed different sets of styles: agree on rank 0's names plus a total.
  const std::map<std::string, double> mine_by_name = totals();
  std::string names;
  if (me == 0)
    for (const auto& [name, t] : mine_by_name) names += name + '\n';
  int len = static_cast<int>(names.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  names.resize(len);
  MPI_Bcast(names.data(), len, MPI_CHAR, 0, world);
  std::vector<std::string> list;
  for (std::size_t a = 0, b; a < names.size(); a = b + 1) {
    b = names.find('\n', a);
    list.push_back(names.substr(a, b - a));
  }
  std::vector<double> mine;
  double total = 0.0;
  for (const auto& [name, t] : mine_by_name) total += t;
  for (const std::string& name : list) {
    const auto it = mine_by_name.find(name);
    mine.push_back(it == mine_by_name.end() ? 0.0 : it->second);
  }
  mine.push_back(total);
  std::vector<double> max(mine.size()), sum(mine.size());
  MPI_Reduce(mine.data(), max.data(), static_cast<int>(mine.size()), MPI_DOUBLE, MPI_MAX, 0, world);
  MPI_Reduce(mine.data(), sum.data(), static_cast<int>(mine.size()), MPI_DOUBLE, MPI_SUM, 0, world);
  if (me != 0) return;
  for (std::size_t k = 0; k < list.size(); ++k)
    std::fprintf(out, "fdem style time %s %.6f %.6f\n", list[k].c_str(), max[k], sum[k] / nprocs);
  std::fprintf(out, "fdem style time total %.6f %.6f\n", max.back(), sum.back() / nprocs);
}

}  // namespace fdem
