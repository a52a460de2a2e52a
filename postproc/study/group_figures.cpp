#include "postproc/study/group_figures.h"

#include "core/atomic_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace fdem::study {

namespace {

namespace fs = std::filesystem;

std::string loading_of(const CaseTemplate& t) {
  for (const auto& [k, v] : t.vars)
    if (k == "loading") return v;
  return "drained";
}

std::string shear_csv(const StudyCase& c) { return (fs::path(c.dir) / "run" / "shear.csv").string(); }

std::string joined(const std::vector<std::string>& w) {
  std::string s;
  for (const auto& x : w) s += (s.empty() ? "" : " ") + x;
  return s;
}

}  // namespace

std::vector<FigureSpec> loading_path_figures(const StudySpec& spec, const std::vector<CaseGroup>& groups,
                                             const std::string& figures_dir) {
  FigureSpec paths{"stress_path.gp", (fs::path(figures_dir) / "stress_paths.png").string(),
                   "Effective stress paths q against p of the undrained and cyclic cases, every seed", {}, {}, {}};
  FigureSpec loops{"cyclic_loops.gp", (fs::path(figures_dir) / "cyclic_loops.png").string(),
                   "Cyclic cases, first seed: the loops q against ε_a and the stress path q against p", {}, {}, {}};
  std::vector<std::string> path_lts, loop_lts;
  for (std::size_t i = 0; i < groups.size() && i < spec.cases.size(); ++i) {
    const std::string loading = loading_of(spec.cases[i]);
    if (loading != "undrained" && loading != "cyclic") continue;
    bool first = true;
    for (const StudyCase* c : groups[i].cases) {
      paths.csvs.push_back(shear_csv(*c));
      paths.titles.push_back(first ? groups[i].title : "-");
      path_lts.push_back(std::to_string(i + 1));
      if (loading == "cyclic" && first) {
        loops.csvs.push_back(shear_csv(*c));
        loops.titles.push_back(groups[i].title);
        loop_lts.push_back(std::to_string(i + 1));
      }
      first = false;
    }
  }
  std::vector<FigureSpec> out;
  if (!paths.csvs.empty()) {
    paths.extra = fmt::format("curve_lw=0.6; lts='{}'", joined(path_lts));
    out.push_back(paths);
  }
  if (!loops.csvs.empty()) {
    loops.extra = fmt::format("lts='{}'", joined(loop_lts));
    out.push_back(loops);
  }
  return out;
}

std::vector<FigureSpec> critical_state_figures(const std::vector<CriticalStateSeries>& series,
                                               const std::string& figures_dir, const std::string& data_dir) {
  if (series.empty()) return {};
  FigureSpec f{"critical_state_line.gp", (fs::path(figures_dir) / "critical_state_line.png").string(),
               "Critical state lines: void ratio against p (log scale) at the critical state; filled: "
               "reached, open: not reached (left out of the fit); lines: e = e_1MPa − λ ln(p / 1 MPa)",
               {}, {}, {}};
  std::vector<std::string> e1s, lambdas;
  fs::create_directories(data_dir);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const auto& s = series[k];
    // A curve shorter than the window has no critical-state estimate to draw.
    if (std::none_of(s.points.begin(), s.points.end(),
                     [](const CriticalStatePoint& pt) { return pt.cs.rows > 0 && std::isfinite(pt.void_ratio); }))
      continue;
    const std::string csv = (fs::path(data_dir) / fmt::format("critical_state_{}.csv", k + 1)).string();
    fdem::write_file_atomically(csv, [&](std::ostream& o) {
      o << "p,e,reached\n";
      for (const auto& pt : s.points)
        if (std::isfinite(pt.void_ratio) && pt.cs.rows > 0)
          o << fmt::format("{},{},{}\n", pt.cs.p, pt.void_ratio, pt.cs.reached ? 1 : 0);
    });
    f.csvs.push_back(csv);
    f.titles.push_back(fmt::format("series-{}", k + 1));
    const bool fitted = std::isfinite(s.line.slope) && s.line.n >= 2;
    e1s.push_back(fitted ? fmt::format("{}", s.line.intercept) : "nan");
    lambdas.push_back(fitted ? fmt::format("{}", s.lambda()) : "nan");
  }
  if (f.csvs.empty()) return {};
  f.extra = fmt::format("e1s='{}'; lambdas='{}'", joined(e1s), joined(lambdas));
  return {f};
}

}  // namespace fdem::study
