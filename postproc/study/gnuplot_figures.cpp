#include "postproc/study/gnuplot_figures.h"

#include "core/atomic_file.h"
#include "postproc/study/ensemble_curves.h"
#include "postproc/study/gnuplot_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>


namespace fdem::study {
namespace fs = std::filesystem;
namespace {

std::string word_list(const std::vector<std::string>& words, const char* what) {
  std::string out;
  for (const auto& w : words) {
    if (w.empty() || w.find_first_of(" \t'\"\n") != std::string::npos)
      throw std::runtime_error(
          fmt::format("gnuplot {} '{}' must be non-empty, without spaces or quotes", what, w));
    out += (out.empty() ? "" : " ") + w;
  }
  return out;
}

std::string shear_csv(const StudyCase& c) { return (fs::path(c.dir) / "run" / "shear.csv").string(); }

// Fig. 7's caption: what the two panels are and where its spikes come from.
constexpr const char* kFig7 =
    "Fig. 7: mean blocking moment M_b vs axial strain; (a) the paper's normalisation, "
    "(b) the bounded form, per grain |Σ r×f_n| / Σ |r||f_n| (docs/method.md §12). A spike "
    "in (a) is one output row: M_b averages over the grains the ratio |Σ r×f_n| / "
    "|Σ r·f_n|, and a concave grain whose contacts in its concavities have r·f_n of the "
    "other sign can nearly cancel the denominator, so that one grain lifts the mean of "
    "~2000; the bounded form, whose denominator cannot cancel, has no spike";
constexpr const char* kFig7Unbounded = "Fig. 7: mean blocking moment M_b vs axial strain";

// "4 seeds", or "3–4 seeds" when the groups drawn differ.
std::string seeds_text(const std::vector<std::size_t>& counts) {
  if (counts.empty()) return "seeds";
  const auto [lo, hi] = std::minmax_element(counts.begin(), counts.end());
  return *lo == *hi ? fmt::format("{} seed{}", *lo, *lo == 1 ? "" : "s")
                    : fmt::format("{}–{} seeds", *lo, *hi);
}

}  // namespace

std::string legend_title(const StudyCase& c) {
  std::string t = fmt::format("D_3={}", c.d3);
  if (c.role == CaseRole::scatter) t += fmt::format("(seed{})", c.seed);
  if (c.role == CaseRole::rate) t += fmt::format("(rate/{})", 1.0 / c.rate_factor);
  return t;
}

std::vector<FigureSpec> study_figures(const std::vector<StudyCase>& cases,
                                      const std::string& figures_dir) {
  // A figure draws the cases whose shear.csv has its columns (gnuplot stops at a missing
  // column), and is left out when none has them.
  const auto with_columns = [&](std::initializer_list<const char*> columns, bool main_only) {
    std::vector<const StudyCase*> out;
    for (const auto& c : cases) {
      bool ok = !(main_only && c.role != CaseRole::main);
      for (const char* col : columns) ok = ok && c.shear.has(col);
      if (ok) out.push_back(&c);
    }
    return out;
  };
  std::vector<FigureSpec> figs;
  const auto add = [&](const char* script, const std::string& caption,
                       const std::vector<const StudyCase*>& drawn) {
    if (drawn.empty()) return;
    FigureSpec f{script, (fs::path(figures_dir) / script).replace_extension(".png").string(),
                 caption, {}, {}, {}};
    for (const StudyCase* c : drawn) {
      f.csvs.push_back(shear_csv(*c));
      f.titles.push_back(legend_title(*c));
    }
    figs.push_back(f);
  };
  add("fig3_stress_volume.gp", "Fig. 3: stress ratio q/p and volumetric strain ε_v vs axial strain",
      with_columns({"eps_a", "q_over_p", "eps_v"}, false));
  add("fig4_anisotropy.gp", "Fig. 4: anisotropies a_c, a_n, a_t vs axial strain",
      with_columns({"eps_a", "a_c", "a_n", "a_t"}, true));
  const StudyCase* sff = nullptr;
  for (const StudyCase* c : with_columns({"eps_a", "q_over_p", "a_c", "a_n", "a_t"}, true))
    if (!sff || std::fabs(c->d3 - 0.06) < std::fabs(sff->d3 - 0.06)) sff = c;
  if (sff)
    add("fig5_stress_force_fabric.gp",
        fmt::format("Fig. 5: stress–force–fabric check, D3 = {}", sff->d3), {sff});
  {
    const auto drawn = with_columns({"eps_a", "m_b"}, true);
    bool bounded = !drawn.empty();
    for (const StudyCase* c : drawn) bounded = bounded && c->shear.has("m_b_bounded");
    add("fig7_blocking_moment.gp", bounded ? kFig7 : kFig7Unbounded, drawn);
    if (bounded) figs.back().extra = "bounded=1";
  }
  add("fig8_rotation_mobility.gp", "Fig. 8: mean rotation mobility vs axial strain",
      with_columns({"eps_a", "rotation_mobility"}, true));
  return figs;
}

std::vector<FigureSpec> ensemble_figures(const std::vector<CaseGroup>& groups,
                                         const std::string& figures_dir, const std::string& grouped_by,
                                         const std::string& data_dir_given) {
  const fs::path data_dir = data_dir_given.empty() ? fs::path(figures_dir) / "ensemble" : fs::path(data_dir_given);
  fs::create_directories(data_dir);
  struct Mean {
    const CaseGroup* group;
    int lt;  // linetype: the group's place in `groups` (default-rate D3s first)
    std::string csv;
    CsvColumns curves;
  };
  std::vector<Mean> means;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const auto& g = groups[i];
    Mean m{&g, static_cast<int>(i) + 1,
           (data_dir / fmt::format("mean_{}.csv", g.id)).string(),
           mean_curves(g.cases, {"q_over_p", "eps_v", "a_c", "a_n", "a_t", "m_b",
                                 "m_b_bounded", "rotation_mobility"})};
    if (m.curves.rows() == 0) continue;
    fdem::write_file_atomically(m.csv, [&](std::ostream& o) { o << curves_csv(m.curves); });
    means.push_back(std::move(m));
  }
  std::vector<FigureSpec> figs;
  const auto lts = [](const std::vector<int>& v) {
    std::string s;
    for (int x : v) s += (s.empty() ? "" : " ") + std::to_string(x);
    return s;
  };
  // optional: a column the script draws as well when every curve has it (flag=1).
  const auto add = [&](const char* script, const std::string& caption,
                       std::initializer_list<const char*> columns, bool with_slow,
                       const char* optional = nullptr, const char* flag = nullptr,
                       const std::string& caption_without = "") {
    const std::string stem = fs::path(script).stem().string();
    // Mean ± standard error.
    std::vector<int> mean_lt;
    std::vector<std::size_t> seeds_per_group;
    std::vector<std::string> csvs, titles;
    bool all_optional = optional != nullptr;
    for (const auto& m : means) {
      if (m.group->slow && !with_slow) continue;
      bool ok = true;
      for (const char* c : columns) ok = ok && m.curves.has(c);
      if (!ok) continue;
      csvs.push_back(m.csv);
      titles.push_back(m.group->title);
      mean_lt.push_back(m.lt);
      seeds_per_group.push_back(m.group->cases.size());
      all_optional = all_optional && m.curves.has(optional);
    }
    if (csvs.empty()) return;
    const std::string base = all_optional || caption_without.empty() ? caption : caption_without;
    const std::string seeds_n = seeds_text(seeds_per_group);
    FigureSpec mean{script, (fs::path(figures_dir) / (stem + ".png")).string(),
                    fmt::format("{}. Mean over the seeds per {} ({}); shaded band: ± one standard "
                                "error of that mean (sd/√n)",
                                base, grouped_by, seeds_n),
                    csvs, titles, {}};
    mean.extra = fmt::format("band=1; lts='{}'; band_note='± 1 SE ({})'", lts(mean_lt), seeds_n);
    if (all_optional) mean.extra += fmt::format("; {}=1", flag);
    figs.push_back(mean);
    // Every seed, thin, one key entry per group.
    FigureSpec seeds{script, (fs::path(figures_dir) / (stem + "_seeds.png")).string(),
                     base + ". Every seed (thin lines), coloured by " + grouped_by, {}, {}, {}};
    bool seeds_optional = optional != nullptr;
    std::vector<int> seed_lt;
    for (std::size_t i = 0; i < groups.size(); ++i) {
      const auto& g = groups[i];
      if (g.slow && !with_slow) continue;
      bool first = true;
      for (const StudyCase* c : g.cases) {
        bool ok = true;
        for (const char* col : columns) ok = ok && c->shear.has(col);
        if (!ok) continue;
        seeds.csvs.push_back(shear_csv(*c));
        seeds.titles.push_back(first ? g.title : "-");
        seed_lt.push_back(static_cast<int>(i) + 1);
        seeds_optional = seeds_optional && c->shear.has(optional);
        first = false;
      }
    }
    seeds.extra = fmt::format("curve_lw=0.5; lts='{}'", lts(seed_lt));
    if (seeds_optional) seeds.extra += fmt::format("; {}=1", flag);
    if (seeds_optional != all_optional && !caption_without.empty())
      seeds.caption = (seeds_optional ? caption : caption_without) + ". Every seed (thin lines), coloured by " + grouped_by;
    figs.push_back(seeds);
  };
  add("fig3_stress_volume.gp", "Fig. 3: stress ratio q/p and volumetric strain ε_v vs axial strain",
      {"q_over_p", "eps_v"}, true);
  add("fig4_anisotropy.gp", "Fig. 4: anisotropies a_c, a_n, a_t vs axial strain",
      {"a_c", "a_n", "a_t"}, false);
  const Mean* sff = nullptr;
  for (const auto& m : means) {
    if (m.group->slow) continue;
    bool ok = true;
    for (const char* c : {"q_over_p", "a_c", "a_n", "a_t"}) ok = ok && m.curves.has(c);
    if (ok && (!sff || std::fabs(m.group->d3 - 0.06) < std::fabs(sff->group->d3 - 0.06)))
      sff = &m;
  }
  if (sff)
    figs.push_back({"fig5_stress_force_fabric.gp",
                    (fs::path(figures_dir) / "fig5_stress_force_fabric.png").string(),
                    fmt::format("Fig. 5: stress–force–fabric check, D3 = {}, mean curves of "
                                "{} seeds",
                                sff->group->d3, sff->group->cases.size()),
                    {sff->csv},
                    {sff->group->title},
                    {}});
  add("fig7_blocking_moment.gp", kFig7, {"m_b"}, false, "m_b_bounded", "bounded", kFig7Unbounded);
  add("fig8_rotation_mobility.gp", "Fig. 8: mean rotation mobility vs axial strain",
      {"rotation_mobility"}, false);
  return figs;
}

std::string gnuplot_expression(const FigureSpec& f, const std::string& scripts_dir) {
  if (f.csvs.size() != f.titles.size())
    throw std::runtime_error(fmt::format("{}: {} curves but {} titles", f.script,
                                         f.csvs.size(), f.titles.size()));
  std::string e = fmt::format("figdir='{}'; cases='{}'; titles='{}'",
                              word_list({scripts_dir}, "path"), word_list(f.csvs, "path"),
                              word_list(f.titles, "title"));
  if (!f.extra.empty()) e += "; " + f.extra;
  return e;
}

void render_figure(const FigureSpec& f, const std::string& scripts_dir) {
  run_gnuplot((fs::path(scripts_dir) / f.script).string(), gnuplot_expression(f, scripts_dir),
              f.png);
}

}  // namespace fdem::study
