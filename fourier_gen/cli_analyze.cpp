// fourier_gen analyze: D_n spectrum of a contour CSV, or of every grain of a binary
// image with the mean and standard deviation of D_n over the grains.
#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/fourier_analysis.h"
#include "fourier_gen/cli_commands.h"
#include "fourier_gen/cli_image_options.h"
#include "fourier_gen/cli_output.h"
#include "fourier_gen/csv_io.h"
#include "fourier_gen/grain_files.h"
#include "fourier_gen/own_grains.h"

namespace fdem::cli {

namespace {

struct Opts {
  std::string contour, image, out, grains, spectrum_out;
  int n_angles = 128, n_max = 64;
  ImageContourOptions img;
};

// "n D_n" lines: the format --spectrum reads, so a measured sand can be regenerated.
void write_spectrum_file(const std::string& path, const std::vector<double>& D, const std::string& comment) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "# " << comment << "\n";
    for (std::size_t n = 0; n < D.size(); ++n) out << fmt::format("{} {}\n", n, n == 0 ? 1.0 : D[n]);
  });
}

void run(const Opts& o) {
  if (!o.contour.empty()) {
    const OwnGrain g = read_own_grain_csv(o.contour);
    const ContourAnalysis a = analyze_own_grain(g, o.n_angles, o.n_max);
    const auto& D = a.shape.spectrum.D;
    const Vec2 c = polygon_properties(g.contour).centroid;
    if (a.origin == c)
      fmt::print("r0 {} centre {} {} (the area centroid)\n", a.r0, a.origin.x(), a.origin.y());
    else
      fmt::print("r0 {} centre {} {} (a point that sees the whole contour; the area centroid {} {} does not)\n", a.r0,
                 a.origin.x(), a.origin.y(), c.x(), c.y());
    std::vector<std::vector<double>> rows;
    for (std::size_t n = 0; n < D.size(); ++n) rows.push_back({double(n), D[n], a.shape.phase[n]});
    for (int n = 1; n <= std::min(o.n_max, 8); ++n) fmt::print("D{} {:.6f}\n", n, D[n]);
    if (!o.out.empty()) write_csv(o.out, {"n", "D", "phase"}, rows);
    if (!o.spectrum_out.empty()) write_spectrum_file(o.spectrum_out, D, "fourier_gen analyze " + o.contour);
    return;
  }
  const std::vector<OwnGrain> grains = read_own_grains_image(o.image, o.img);
  std::vector<double> sum(o.n_max + 1, 0.0), sum2(o.n_max + 1, 0.0);
  std::vector<std::vector<double>> per_grain;
  // cx, cy: the area centroid; centre_x, centre_y (appended later): the descriptor's centre.
  std::vector<std::string> header{"grain", "r0", "area", "cx", "cy"};
  for (int n = 1; n <= o.n_max; ++n) header.push_back(fmt::format("D{}", n));
  header.insert(header.end(), {"centre_x", "centre_y"});
  int off_centroid = 0;
  for (std::size_t k = 0; k < grains.size(); ++k) {
    const ContourAnalysis a = analyze_own_grain(grains[k], o.n_angles, o.n_max);
    const PolygonProperties pp = polygon_properties(grains[k].contour);
    off_centroid += a.origin != pp.centroid;
    std::vector<double> row{double(k), a.r0, pp.area, pp.centroid.x(), pp.centroid.y()};
    for (int n = 1; n <= o.n_max; ++n) {
      const double d = a.shape.spectrum.D[n];
      sum[n] += d, sum2[n] += d * d;
      row.push_back(d);
    }
    row.insert(row.end(), {a.origin.x(), a.origin.y()});
    per_grain.push_back(std::move(row));
  }
  const double g = grains.size();
  std::vector<double> mean(o.n_max + 1, 1.0);
  std::vector<std::vector<double>> rows{{0.0, 1.0, 0.0}};
  for (int n = 1; n <= o.n_max; ++n) {
    mean[n] = sum[n] / g;
    // Sample standard deviation; 0 for a single grain.
    const double var = g > 1 ? std::max(0.0, (sum2[n] - g * mean[n] * mean[n]) / (g - 1)) : 0.0;
    rows.push_back({double(n), mean[n], std::sqrt(var)});
  }
  if (off_centroid == 0)
    fmt::print("grains {}\n", grains.size());
  else
    fmt::print("grains {} ({} about a point that sees the whole outline, not the area centroid: --grains centre_x, "
               "centre_y)\n", grains.size(), off_centroid);
  for (int n = 1; n <= std::min(o.n_max, 8); ++n) fmt::print("D{} mean {:.6f} std {:.6f}\n", n, rows[n][1], rows[n][2]);
  if (!o.out.empty()) write_csv(o.out, {"n", "mean", "std"}, rows);
  if (!o.grains.empty()) write_csv(o.grains, header, per_grain);
  if (!o.spectrum_out.empty()) write_spectrum_file(o.spectrum_out, mean, "mean over the grains of " + o.image);
}

}  // namespace

void add_analyze_command(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("analyze", "Fourier spectrum D_n of a contour CSV or of the grains of a binary image");
  auto* c = cmd->add_option("--in", o->contour,
                            "contour CSV (x,y), analysed about its area centroid, or if that does not see the whole "
                            "contour, about a point that does")->check(CLI::ExistingFile);
  auto* i = cmd->add_option("--image", o->image, "binary image (.png or .pgm), one closed outline per grain")->check(CLI::ExistingFile);
  c->excludes(i);
  i->excludes(c);
  cmd->add_option("--angles", o->n_angles, "number N of resampling angles")->check(CLI::Range(16, 4096))->capture_default_str();
  cmd->add_option("--nmax", o->n_max, "highest harmonic (<= N/2)")->check(CLI::Range(1, 2048))->capture_default_str();
  cmd->add_option("--out", o->out, "CSV: n,D,phase for --in; n,mean,std for --image")->check(output_file());
  cmd->add_option("--grains", o->grains, "per-grain CSV for --image: grain,r0,area,cx,cy,D1..Dnmax,centre_x,centre_y")->needs(i)->check(output_file());
  cmd->add_option("--spectrum-out", o->spectrum_out, "spectrum file 'n D_n' (the mean for --image), readable by --spectrum")
      ->check(output_file());
  add_image_options(cmd, o->img, i);
  cmd->callback([o] {
    if (o->contour.empty() && o->image.empty()) throw CLI::RequiredError("--in or --image");
    if (o->n_max > o->n_angles / 2)
      throw CLI::ValidationError("--nmax", fmt::format("{} exceeds --angles/2 = {}", o->n_max, o->n_angles / 2));
    refuse_output_over_input({{"--in", o->contour}, {"--image", o->image}},
                             {{"--out", o->out}, {"--grains", o->grains}, {"--spectrum-out", o->spectrum_out}});
    run(*o);
  });
}

}  // namespace fdem::cli
