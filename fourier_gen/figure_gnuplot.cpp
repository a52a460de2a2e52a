#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "fourier_gen/figure_grains.h"

namespace fdem {

namespace fs = std::filesystem;

namespace {

// Draws the panels into tmp_png (the temporary file of the atomic write of png_path).
void run_gnuplot(const std::string& tmp_png, const std::string& png_path, const std::vector<FigureGrain>& grains) {
  char tmpl[] = "/tmp/fdem_figure_XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("figure: cannot create a temporary directory");
  const fs::path dir(tmpl);
  double half = 0.0;  // common half-width so every panel has the same scale
  for (const FigureGrain& g : grains) {
    std::ofstream c(dir / fmt::format("contour{}.dat", &g - grains.data()));
    for (const Vec2& v : g.contour) c << fmt::format("{} {}\n", v.x(), v.y()), half = std::max(half, v.cwiseAbs().maxCoeff());
    c << fmt::format("{} {}\n", g.contour.front().x(), g.contour.front().y());
    std::ofstream s(dir / fmt::format("circles{}.dat", &g - grains.data()));
    for (const Circle& k : g.circles) s << fmt::format("{} {} {}\n", k.c.x(), k.c.y(), k.r);
  }
  half *= 1.08;
  std::ofstream gp(dir / "plot.gp");
  gp << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
     << fmt::format("  set terminal pngcairo size {},460 font 'Sans,12'\n", 400 * grains.size())
     << "} else {\n"
     << fmt::format("  set terminal png size {},460\n", 400 * grains.size()) << "}\n"
     << fmt::format("set output '{}'\n", tmp_png)
     << fmt::format("set multiplot layout 1,{}\n", grains.size())
     << "set size ratio -1\nunset key\nunset xtics\nunset ytics\nunset border\n"
     << fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\n", -half, half, -half, half)
     << "set style fill transparent solid 0.35 noborder\n";
  for (std::size_t k = 0; k < grains.size(); ++k)
    gp << fmt::format("set title '{}'\n", panel_title(grains[k]))
       << fmt::format("plot '{}' using 1:2:3 with circles lc rgb '#3b75af', \\\n"
                      "     '{}' using 1:2:3 with circles lc rgb '#1f3f66' lw 0.6 fs empty, \\\n"
                      "     '{}' using 1:2 with lines lc rgb 'black' lw 2\n",
                      (dir / fmt::format("circles{}.dat", k)).string(), (dir / fmt::format("circles{}.dat", k)).string(),
                      (dir / fmt::format("contour{}.dat", k)).string());
  gp << "unset multiplot\n";
  gp.close();
  const int status = std::system(fmt::format("gnuplot '{}' > '{}' 2>&1", (dir / "plot.gp").string(), (dir / "gnuplot.log").string()).c_str());
  std::string log;
  if (status != 0) {
    std::ifstream l(dir / "gnuplot.log");
    log.assign(std::istreambuf_iterator<char>(l), {});
  }
  fs::remove_all(dir);
  if (status != 0) throw std::runtime_error(fmt::format("{}: gnuplot failed (status {}): {}", png_path, status, log));
}

}  // namespace

std::string panel_title(const FigureGrain& g) {
  const std::size_t n = g.circles.size();
  return fmt::format("{}  ({} circle{})", g.label, n, n == 1 ? "" : "s");
}

void plot_grains_png(const std::string& png_path, const std::vector<FigureGrain>& grains) {
  if (grains.empty()) throw std::invalid_argument("figure: no grains to plot");
  write_file_atomically_via(png_path, [&](const std::string& tmp) { run_gnuplot(tmp, png_path, grains); }, ".png");
}

}  // namespace fdem
