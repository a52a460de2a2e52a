// fourier_gen analyze: D_n spectrum and shape indices of a contour CSV, or of every grain
// of a binary image with the mean and standard deviation of D_n over the grains, the
// grains touching the border dropped and those that look merged flagged.
#include <cmath>
#include <iostream>
#include <stdexcept>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/fourier_analysis.h"
#include "fourier_gen/cli_commands.h"
#include "fourier_gen/cli_image_options.h"
#include "fourier_gen/cli_output.h"
#include "fourier_gen/csv_io.h"
#include "fourier_gen/grain_files.h"
#include "fourier_gen/own_grains.h"
#include "fourier_gen/shape_summary.h"

namespace fdem::cli {

namespace {

struct Opts {
  std::string contour, image, out, grains, spectrum_out;
  int n_angles = 128, n_max = 64;
  ImageContourOptions img;
  MergedBlobRule merged;
  bool drop_merged = false;
  double index_smoothing = 3.0;  // pixels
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
    const std::vector<double> shape = shape_index_values(shape_indices(g.contour));
    for (std::size_t k = 0; k < shape.size(); ++k) fmt::print("{} {:.4f}\n", shape_index_names()[k], shape[k]);
    if (!o.out.empty()) write_csv(o.out, {"n", "D", "phase"}, rows);
    if (!o.spectrum_out.empty()) write_spectrum_file(o.spectrum_out, D, "fourier_gen analyze " + o.contour);
    return;
  }
  const OwnImageGrains traced = read_own_grains_image(o.image, o.img);
  const std::vector<OwnGrain>& grains = traced.grains;
  std::vector<double> areas;
  std::vector<ShapeIndices> shapes;
  for (const OwnGrain& grain : grains) {
    areas.push_back(polygon_properties(grain.contour).area);
    try {
      shapes.push_back(shape_indices(smoothed_outline(grain.contour, o.index_smoothing * o.img.pixel_size)));
    } catch (const std::invalid_argument& e) {  // an outline the indices refuse, named by its grain
      throw std::runtime_error(fmt::format("{}: {} (--index-smoothing {} pixels; raise --min-pixels to leave it out)",
                                           grain.name, e.what(), o.index_smoothing));
    }
  }
  const MergedBlobs merged = find_merged_blobs(areas, shapes, o.merged);
  std::vector<double> sum(o.n_max + 1, 0.0), sum2(o.n_max + 1, 0.0);
  std::vector<std::vector<double>> per_grain;
  std::vector<ShapeIndices> kept_shapes;
  std::vector<std::size_t> flagged;
  // cx, cy: the area centroid; centre_x, centre_y (appended later): the descriptor's centre.
  std::vector<std::string> header{"grain", "r0", "area", "cx", "cy"};
  for (int n = 1; n <= o.n_max; ++n) header.push_back(fmt::format("D{}", n));
  header.insert(header.end(), {"centre_x", "centre_y"});
  header.insert(header.end(), shape_index_names().begin(), shape_index_names().end());
  header.push_back("merged");
  int off_centroid = 0;
  for (std::size_t k = 0; k < grains.size(); ++k) {
    if (merged.flagged[k]) flagged.push_back(k);
    if (merged.flagged[k] && o.drop_merged) continue;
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
    for (double v : shape_index_values(shapes[k])) row.push_back(v);
    row.push_back(merged.flagged[k] ? 1.0 : 0.0);
    per_grain.push_back(std::move(row));
    kept_shapes.push_back(shapes[k]);
  }
  if (per_grain.empty())
    throw std::runtime_error(fmt::format("{}: all {} grains look merged and --drop-merged leaves none", o.image,
                                         grains.size()));
  const double g = per_grain.size();
  std::vector<double> mean(o.n_max + 1, 1.0);
  std::vector<std::vector<double>> rows{{0.0, 1.0, 0.0}};
  for (int n = 1; n <= o.n_max; ++n) {
    mean[n] = sum[n] / g;
    // Sample standard deviation; 0 for a single grain.
    const double var = g > 1 ? std::max(0.0, (sum2[n] - g * mean[n] * mean[n]) / (g - 1)) : 0.0;
    rows.push_back({double(n), mean[n], std::sqrt(var)});
  }
  if (off_centroid == 0)
    fmt::print("grains {}\n", per_grain.size());
  else
    fmt::print("grains {} ({} about a point that sees the whole outline, not the area centroid: --grains centre_x, "
               "centre_y)\n", per_grain.size(), off_centroid);
  fmt::print("dropped: {} grain{} touching the image border\n", traced.cut_by_border, traced.cut_by_border == 1 ? "" : "s");
  fmt::print("merged blobs (solidity < {:g} x median {:.4f}, or area > {:g} x median {:.6g}): {} flagged{}{}\n",
             o.merged.solidity_fraction, merged.median_solidity, o.merged.area_factor, merged.median_area, merged.count,
             flagged.empty() ? "" : fmt::format(" (grain {})", fmt::join(flagged, ", ")),
             flagged.empty() ? "" : o.drop_merged ? ", left out (--drop-merged)" : ", kept (column merged = 1)");
  for (int n = 1; n <= std::min(o.n_max, 8); ++n) fmt::print("D{} mean {:.6f} std {:.6f}\n", n, rows[n][1], rows[n][2]);
  fmt::print("{}", shape_summary_text(kept_shapes));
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
  cmd->add_option("--grains", o->grains,
                  "per-grain CSV for --image: grain,r0,area,cx,cy,D1..Dnmax,centre_x,centre_y, the shape indices, merged")
      ->needs(i)->check(output_file());
  cmd->add_option("--spectrum-out", o->spectrum_out, "spectrum file 'n D_n' (the mean for --image), readable by --spectrum")
      ->check(output_file());
  add_image_options(cmd, o->img, i);
  cmd->add_option("--merged-solidity", o->merged.solidity_fraction,
                  "flag a traced grain as merged blob when its solidity is below this fraction of the median")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str()->needs(i);
  cmd->add_option("--merged-area", o->merged.area_factor,
                  "flag a traced grain as merged blob when its area exceeds this multiple of the median")
      ->check(CLI::Range(1.0, 1e6))->capture_default_str()->needs(i);
  cmd->add_option("--index-smoothing", o->index_smoothing,
                  "Gaussian width (pixels) that smooths each traced outline's pixel staircase before its shape "
                  "indices are measured")
      ->check(CLI::Range(0.1, 100.0))->capture_default_str()->needs(i);
  cmd->add_flag("--drop-merged", o->drop_merged, "leave the flagged merged blobs out of the rows and statistics")->needs(i);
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
