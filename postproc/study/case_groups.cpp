#include "postproc/study/case_groups.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace fdem::study {
namespace {

// D3 values come from case.json as written by the runner (%g of the --d3 list): equal
// D3 means equal to 1e-9.
bool same_d3(double a, double b) { return std::fabs(a - b) < 1e-9; }

bool is_slow(const StudyCase& c) { return c.role == CaseRole::rate; }

bool same_group(const StudyCase& a, const StudyCase& b) {
  return same_d3(a.d3, b.d3) && is_slow(a) == is_slow(b) &&
         (!is_slow(a) || std::fabs(a.rate_factor - b.rate_factor) < 1e-9);
}

bool name_carries_seed(const StudyCase& c) {
  const std::string suffix = fmt::format("_s{}", c.seed);
  return c.name.size() > suffix.size() &&
         c.name.compare(c.name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string group_id(const StudyCase& c) {
  std::string id = fmt::format("d3_{:.2f}", c.d3);
  if (is_slow(c)) id += fmt::format("_slow{:g}", 1.0 / c.rate_factor);
  return id;
}

const CaseGroup* find_group(const std::vector<CaseGroup>& groups, const StudyCase& c) {
  for (const auto& g : groups)
    if (same_group(*g.cases.front(), c)) return &g;
  return nullptr;
}

std::vector<int> CaseGroup::seeds() const {
  std::vector<int> s;
  for (const StudyCase* c : cases) s.push_back(c->seed);
  return s;
}

std::vector<CaseGroup> group_cases(const std::vector<StudyCase>& cases) {
  std::vector<CaseGroup> groups;
  for (const auto& c : cases) {
    if (!c.done) continue;
    auto it = std::find_if(groups.begin(), groups.end(), [&](const CaseGroup& g) {
      return same_group(*g.cases.front(), c);
    });
    if (it == groups.end()) {
      CaseGroup g;
      g.d3 = c.d3;
      g.slow = is_slow(c);
      g.rate_factor = g.slow ? c.rate_factor : 1.0;
      g.id = group_id(c);
      g.label = fmt::format("D3={}", c.d3);
      g.title = fmt::format("D_3={}", c.d3);
      if (g.slow) {
        const double slower = 1.0 / c.rate_factor;
        g.label += fmt::format(" rate/{:g}", slower);
        g.title += fmt::format("(rate/{:g})", slower);
      }
      groups.push_back(g);
      it = groups.end() - 1;
    }
    it->cases.push_back(&c);
  }
  for (auto& g : groups)
    std::sort(g.cases.begin(), g.cases.end(), [](const StudyCase* a, const StudyCase* b) {
      return std::tie(a->seed, a->name) < std::tie(b->seed, b->name);
    });
  std::sort(groups.begin(), groups.end(), [](const CaseGroup& a, const CaseGroup& b) {
    return std::tie(a.slow, a.d3, a.rate_factor) < std::tie(b.slow, b.d3, b.rate_factor);
  });
  return groups;
}

std::vector<const StudyCase*> default_rate_cases(const std::vector<StudyCase>& cases,
                                                 int parity) {
  std::vector<const StudyCase*> out;
  for (const auto& c : cases)
    if (c.done && !is_slow(c) && (parity < 0 || std::abs(c.seed) % 2 == parity))
      out.push_back(&c);
  return out;
}

DedupResult drop_duplicate_seeds(std::vector<StudyCase> cases) {
  DedupResult r;
  std::vector<bool> drop(cases.size(), false);
  // Better of two cases with the same group and seed: finished, then named with its seed,
  // then first by name.
  const auto better = [](const StudyCase& a, const StudyCase& b) {
    if (a.done != b.done) return a.done;
    if (name_carries_seed(a) != name_carries_seed(b)) return name_carries_seed(a);
    return a.name < b.name;
  };
  for (std::size_t i = 0; i < cases.size(); ++i)
    for (std::size_t j = i + 1; j < cases.size(); ++j) {
      if (drop[i] || drop[j] || cases[i].seed != cases[j].seed ||
          !same_group(cases[i], cases[j]))
        continue;
      const std::size_t keep = better(cases[i], cases[j]) ? i : j, out = i + j - keep;
      drop[out] = true;
      r.notes.push_back(fmt::format(
          "{} left out: the same D3, rate and seed ({}) as {}, which is used", cases[out].name,
          cases[out].seed, cases[keep].name));
    }
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (!drop[i]) r.kept.push_back(std::move(cases[i]));
  return r;
}

bool is_ensemble(const std::vector<CaseGroup>& groups) {
  bool any = false;
  for (const auto& g : groups) {
    if (g.slow) continue;
    any = true;
    if (g.cases.size() < 2) return false;
  }
  return any;
}

std::string seeds_description(const std::vector<CaseGroup>& groups) {
  std::set<int> seeds;
  for (const auto& g : groups)
    if (!g.slow)
      for (int s : g.seeds()) seeds.insert(s);
  if (seeds.empty()) return "none";
  const std::vector<int> v(seeds.begin(), seeds.end());
  if (v.size() >= 3 && v.back() - v.front() + 1 == static_cast<int>(v.size()))
    return fmt::format("{}–{}", v.front(), v.back());
  return fmt::format("{}", fmt::join(v, ", "));
}

}  // namespace fdem::study
