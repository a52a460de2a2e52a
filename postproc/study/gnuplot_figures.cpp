#include "postproc/study/gnuplot_figures.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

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

}  // namespace

std::string legend_title(const StudyCase& c) {
  std::string t = fmt::format("D_3={}", c.d3);
  if (c.role == CaseRole::scatter) t += fmt::format("(seed{})", c.seed);
  if (c.role == CaseRole::rate) t += fmt::format("(rate/{})", 1.0 / c.rate_factor);
  return t;
}

std::vector<FigureSpec> study_figures(const std::vector<StudyCase>& cases,
                                      const std::string& figures_dir) {
  std::vector<std::string> main_csv, main_title, all_csv, all_title;
  const StudyCase* sff = nullptr;
  for (const auto& c : cases) {
    all_csv.push_back(shear_csv(c));
    all_title.push_back(legend_title(c));
    if (c.role != CaseRole::main) continue;
    main_csv.push_back(shear_csv(c));
    main_title.push_back(legend_title(c));
    if (!sff || std::fabs(c.d3 - 0.06) < std::fabs(sff->d3 - 0.06)) sff = &c;
  }
  std::vector<FigureSpec> figs;
  if (main_csv.empty()) return figs;
  const auto png = [&](const char* name) { return (fs::path(figures_dir) / name).string(); };
  figs.push_back({"fig3_stress_volume.gp", png("fig3_stress_volume.png"),
                  "Fig. 3: stress ratio q/p and volumetric strain ε_v vs axial strain",
                  all_csv, all_title});
  figs.push_back({"fig4_anisotropy.gp", png("fig4_anisotropy.png"),
                  "Fig. 4: anisotropies a_c, a_n, a_t vs axial strain", main_csv, main_title});
  figs.push_back({"fig5_stress_force_fabric.gp", png("fig5_stress_force_fabric.png"),
                  fmt::format("Fig. 5: stress–force–fabric check, D3 = {}", sff->d3),
                  {shear_csv(*sff)}, {legend_title(*sff)}});
  figs.push_back({"fig7_blocking_moment.gp", png("fig7_blocking_moment.png"),
                  "Fig. 7: mean blocking moment M_b vs axial strain", main_csv, main_title});
  figs.push_back({"fig8_rotation_mobility.gp", png("fig8_rotation_mobility.png"),
                  "Fig. 8: mean rotation mobility vs axial strain", main_csv, main_title});
  return figs;
}

std::string gnuplot_expression(const FigureSpec& f, const std::string& scripts_dir,
                               const std::string& png_path) {
  if (f.csvs.size() != f.titles.size())
    throw std::runtime_error(fmt::format("{}: {} curves but {} titles", f.script,
                                         f.csvs.size(), f.titles.size()));
  return fmt::format("figdir='{}'; cases='{}'; titles='{}'; out='{}'",
                     word_list({scripts_dir}, "path"), word_list(f.csvs, "path"),
                     word_list(f.titles, "title"), word_list({png_path}, "path"));
}

void render_figure(const FigureSpec& f, const std::string& scripts_dir) {
  const fs::path final_png(f.png);
  if (final_png.has_parent_path()) fs::create_directories(final_png.parent_path());
  const std::string tmp =
      (final_png.parent_path() / fmt::format(".{}.tmp{}.png", final_png.stem().string(), getpid()))
          .string();
  const std::string expr = gnuplot_expression(f, scripts_dir, tmp);
  const std::string script = (fs::path(scripts_dir) / f.script).string();
  std::vector<std::string> args{"gnuplot", "-e", expr, script};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot start gnuplot (is gnuplot-nox installed?)");
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(tmp)) {
    fs::remove(tmp);
    throw std::runtime_error(fmt::format("gnuplot {} failed (status {}) for {}", script,
                                         status, f.png));
  }
  fs::rename(tmp, final_png);
}

}  // namespace fdem::study
