// fourier_gen cluster: ODEC circles for one contour file (--in), for the grains traced in
// an image (--image) or for --count grains generated from a spectrum (batch mode, used by
// bench/bench_shapes.sh), with the quality of each cluster and the LIGGGHTS /
// template-library outputs. A user's grain (--in, --image) whose circles keep too little
// of its shape is refused; batch mode only measures (bench/bench_odec_tradeoff.sh sweeps
// d_min beyond the limits, and pack checks its own grains).
#include "core/sample_defaults.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/fourier_analysis.h"
#include "core/fourier_contour.h"
#include "core/grain_template_library.h"
#include "fourier_gen/cli_commands.h"
#include "fourier_gen/cli_image_options.h"
#include "fourier_gen/cli_output.h"
#include "fourier_gen/limits.h"
#include "fourier_gen/cli_spectrum_options.h"
#include "fourier_gen/csv_io.h"
#include "fourier_gen/grain_files.h"
#include "fourier_gen/liggghts_template.h"
#include "fourier_gen/odec.h"
#include "fourier_gen/own_grains.h"

namespace fdem::cli {

namespace {

// A user's grain below this area coverage is refused (--min-coverage). With the default
// ODEC parameters generated grains reach 0.985 (tests/gen/test_odec.cpp), traced image
// grains 0.98, an L of 1 mm wide, 10 mm long arms 0.89, a 10-vertex star 0.21, the same
// star with each edge cut in 4 0.87 (tests/gen/test_own_grains.cpp).
constexpr double kDefaultMinCoverage = 0.8;

// Below this many vertices the refusal suggests a denser contour: ODEC's contour points
// are the edge midpoints, and fewer points get fewer circles.
constexpr std::size_t kFewVertices = 64;

struct Opts {
  std::string in, image, out, library, report, liggghts;
  SpectrumOptions spec;
  ImageContourOptions img;
  int count = 0;
  std::uint64_t seed = 1;
  OdecParams odec;
  ShapeKeeping keep{0.0, kDefaultMinCoverage};  // the loss only if asked (odec.h, ShapeKeeping)
  double thickness = kDefaultThickness, density = kDefaultDensity;
  bool quality = true;
};

// The files of --liggghts PREFIX: PREFIX.spheres and PREFIX.fix.
constexpr const char* kLiggghtsExtensions[] = {".spheres", ".fix"};

struct Grain {
  Polygon contour;   // grain frame (generated) or the file's / image's frame (own)
  double r0;
  std::string name;  // an own grain's name in messages (own_grains.h); empty if generated
};

// Translates a contour and its circles so the origin is the area centroid.
void centre_on_centroid(Polygon& contour, std::vector<Circle>& circles) {
  const Vec2 c = polygon_properties(contour).centroid;
  for (Vec2& v : contour) v -= c;
  for (Circle& k : circles) k.c -= c;
}

void write_liggghts_files(const std::string& prefix, const TemplateEntry& e, const Opts& o) {
  const std::string spheres = prefix + kLiggghtsExtensions[0];
  write_liggghts_spheres_file(spheres, e.circles);
  LiggghtsTemplateSpec spec;
  spec.density = o.density;
  spec.spheres_file = spheres;
  spec.n_spheres = static_cast<int>(e.circles.size());
  const std::string line = liggghts_particletemplate_line(spec, e.body);
  write_file_atomically(prefix + kLiggghtsExtensions[1], [&](std::ostream& out) {
    out << "# fourier_gen cluster: stock LIGGGHTS multisphere template (mass, inertia of the true contour)\n"
        << line << "\n";
  });
}

void run(const Opts& o) {
  check_odec_params(o.odec);
  std::vector<Grain> grains;
  const auto t0 = std::chrono::steady_clock::now();
  if (!o.in.empty() || !o.image.empty()) {
    const std::vector<OwnGrain> own =
        o.in.empty() ? read_own_grains_image(o.image, o.img).grains : std::vector<OwnGrain>{read_own_grain_csv(o.in)};
    if (own.size() > 1 && !o.out.empty())
      throw std::runtime_error(fmt::format("{}: {} grains traced; --out writes one grain's circles: use --library",
                                           o.image, own.size()));
    // r0 is only the scale of ODEC's parameters and of the quality measures; ODEC itself
    // needs no star-shaped contour, so --r0 lets any simple contour through.
    for (const OwnGrain& g : own)
      grains.push_back({g.contour,
                        o.spec.r0_opt->count() > 0 ? o.spec.r0
                                                   : analyze_own_grain(g, 128, 64, "give --r0 to cluster it without "
                                                                                   "a descriptor").r0,
                        g.name});
  } else {
    const Spectrum s = o.spec.spectrum();
    const int n_points = o.spec.contour_points(s);
    std::mt19937_64 rng(o.seed);
    for (int k = 0; k < o.count; ++k)
      grains.push_back({grain_contour(random_grain_shape(s, rng), o.spec.r0, n_points), o.spec.r0});
  }
  std::vector<std::vector<Circle>> clusters;
  for (std::size_t k = 0; k < grains.size(); ++k) {
    OdecParams p = o.odec;
    p.seed = o.seed + k;
    try {
      clusters.push_back(odec_cluster(grains[k].contour, grains[k].r0, p));
    } catch (const std::exception& e) {
      if (grains[k].name.empty()) throw;
      throw std::runtime_error(fmt::format("{}: {}", grains[k].name, e.what()));  // which grain of an image
    }
  }
  const double t_cluster = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Quality first: a cluster whose circles leave the contour is refused before any
  // output is written.
  std::vector<OdecQuality> q;
  std::vector<double> loss;
  double t_quality = 0.0;
  if (o.quality) {
    const auto t1 = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < grains.size(); ++k) q.push_back(odec_quality(grains[k].contour, grains[k].r0, clusters[k]));
    t_quality = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    for (std::size_t k = 0; k < q.size(); ++k) {
      require_circles_inside(q[k], grains[k].name.empty() ? fmt::format("generated grain {}", k) : grains[k].name);
      Polygon c = grains[k].contour;
      std::vector<Circle> none;
      centre_on_centroid(c, none);  // the departure from a disc is measured about the centroid
      const double departure = shape_departure(c, grains[k].r0);
      loss.push_back(shape_loss(q[k], departure));
      if (grains[k].name.empty()) continue;
      const std::size_t m = c.size();
      require_shape_kept(q[k], departure, o.keep, o.odec, grains[k].name,
                         (m < kFewVertices ? fmt::format("ODEC's contour points are the midpoints of the contour's "
                                                         "{} edges: a contour with more vertices gets more circles; ",
                                                         m)
                                           : std::string()) +
                             "--min-coverage and --max-shape-loss set the limits");
    }
  }

  if (!o.out.empty()) write_circles_csv(o.out, clusters.front());
  if (!o.library.empty() || !o.liggghts.empty()) {
    std::vector<TemplateEntry> entries;
    for (std::size_t k = 0; k < grains.size(); ++k) {
      Polygon c = grains[k].contour;
      std::vector<Circle> cs = clusters[k];
      centre_on_centroid(c, cs);  // a no-op for generated grains; user contours may be off-centre
      entries.push_back(make_template_entry(static_cast<int>(k), c, grains[k].r0, cs, o.thickness, o.density));
    }
    if (!o.library.empty()) write_template_library(o.library, entries);
    if (!o.liggghts.empty()) write_liggghts_files(o.liggghts, entries.front(), o);
  }
  if (!o.quality) {
    fmt::print("grains {} generate+cluster_s {:.3f}\n", grains.size(), t_cluster);
    return;
  }
  if (!o.report.empty()) {
    std::vector<std::vector<double>> rows;
    for (std::size_t k = 0; k < q.size(); ++k)
      rows.push_back({double(k), double(q[k].n_circles), q[k].coverage, q[k].outside_area, q[k].hausdorff,
                      q[k].max_protrusion, loss[k], grains[k].r0});
    write_csv(o.report,
              {"grain", "n_circles", "coverage", "outside_area", "hausdorff_r0", "max_protrusion_r0", "shape_loss", "r0"},
              rows);
  }
  auto mean = [&](auto f) { double s = 0; for (const auto& x : q) s += f(x); return s / q.size(); };
  auto max = [&](auto f) { double s = -INFINITY; for (const auto& x : q) s = std::max(s, f(x)); return s; };
  fmt::print("grains {} generate+cluster_s {:.3f} quality_s {:.3f}\n", grains.size(), t_cluster, t_quality);
  fmt::print("circles mean {:.2f} max {:.0f}\n", mean([](auto& x) { return double(x.n_circles); }), max([](auto& x) { return double(x.n_circles); }));
  fmt::print("coverage mean {:.5f} min {:.5f}\n", mean([](auto& x) { return x.coverage; }), -max([](auto& x) { return -x.coverage; }));
  fmt::print("outside_area mean {:.6f} max {:.6f}\n", mean([](auto& x) { return x.outside_area; }), max([](auto& x) { return x.outside_area; }));
  fmt::print("hausdorff_r0 mean {:.5f} max {:.5f}\n", mean([](auto& x) { return x.hausdorff; }), max([](auto& x) { return x.hausdorff; }));
  fmt::print("max_protrusion_r0 mean {:.6f} max {:.6f}\n", mean([](auto& x) { return x.max_protrusion; }), max([](auto& x) { return x.max_protrusion; }));
  double loss_sum = 0.0, loss_max = 0.0;
  for (double l : loss) loss_sum += l, loss_max = std::max(loss_max, l);
  fmt::print("shape_loss mean {:.5f} max {:.5f}\n", loss_sum / loss.size(), loss_max);
}

}  // namespace

void add_cluster_command(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "cluster",
      "fill grain contours with ODEC circles; prints circles per grain, area coverage, area "
      "outside the contour, Hausdorff distance, largest protrusion (relative to r0) and shape loss");
  auto* in = cmd->add_option("--in", o->in, "contour CSV (x,y)")->check(CLI::ExistingFile);
  auto* image = cmd->add_option("--image", o->image,
                                "binary image (.png or .pgm): cluster every grain traced in it (as analyze --image)")
                    ->check(CLI::ExistingFile)->excludes(in);
  cmd->add_option("--out", o->out, "circles CSV (x,y,r) in the frame of the input contour")->check(output_file());
  o->spec.add_to(cmd, false);
  o->spec.r0_opt->description("mean radius r0 (m); for --in and --image, default: each contour's mean radius about "
                              "its descriptor's centre (analyze)");
  auto* count = cmd->add_option("--count", o->count, "batch mode: generate and cluster this many grains")
                    ->check(count_up_to(limits::kMaxGrains, "the documented limit of grains per run"))->excludes(in)
                    ->excludes(image);
  in->excludes(o->spec.d3_opt)->excludes(o->spec.file_opt)->excludes(o->spec.sand_opt);
  image->excludes(o->spec.d3_opt)->excludes(o->spec.file_opt)->excludes(o->spec.sand_opt);
  add_image_options(cmd, o->img, image);
  cmd->add_option("--seed", o->seed, "seed (phases in batch mode; ODEC tie-breaking)")
      ->check(seed())->capture_default_str();
  cmd->add_option("--d-min", o->odec.d_min, "ODEC covered-band width d_min (× r0)")->capture_default_str();
  cmd->add_option("--r-min", o->odec.r_min, "ODEC smallest circle radius R_min (× r0)")->capture_default_str();
  cmd->add_option("--p-max", o->odec.p_max, "ODEC largest uncovered fraction of contour points")->capture_default_str();
  cmd->add_option("--min-coverage", o->keep.min_coverage,
                  "refuse a grain of --in or --image whose circles cover less than this fraction of its area")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--max-shape-loss", o->keep.max_shape_loss,
                  "refuse a grain of --in or --image whose circles are further from its contour (Hausdorff) than "
                  "this fraction of the grain's departure from a disc, as pack does (0: not checked; an uncovered "
                  "spot inside the circles counts too, docs/formats.md)")
      ->check(non_negative())->capture_default_str();
  cmd->add_option("--thickness", o->thickness, "prism thickness t (m) for mass and inertia")
      ->check(length_m())->capture_default_str();
  cmd->add_option("--density", o->density, "density (kg/m^3)")->check(positive("kg/m^3"))->capture_default_str();
  cmd->add_option("--library", o->library, "write the template library (docs/formats.md)")->check(output_file());
  cmd->add_option("--liggghts", o->liggghts,
                  "write PREFIX.spheres (stock spheres file) and PREFIX.fix (particletemplate/multisphere line) "
                  "for the first grain")
      ->check(CLI::Validator(
          [](std::string& prefix) -> std::string {
            for (const char* ext : kLiggghtsExtensions) {
              std::string path = prefix + ext;
              const std::string e = output_file().operator()(path);
              if (!e.empty()) return e;
            }
            return {};
          },
          "PREFIX", "liggghts_prefix"));
  cmd->add_option("--report", o->report, "per-grain quality CSV")->check(output_file());
  cmd->add_flag("!--no-quality", o->quality, "skip the quality measures (timing only)");
  cmd->callback([o] {
    if (o->in.empty() && o->image.empty() && o->count == 0)
      throw CLI::RequiredError("--in, --image or --count (with --d3/--spectrum)");
    if (o->count > 1 && !o->out.empty())
      throw CLI::ValidationError("--out", "writes one grain's circles; with --count > 1 use --library");
    std::vector<OptionFile> outputs{{"--out", o->out}, {"--library", o->library}, {"--report", o->report}};
    if (!o->liggghts.empty())
      for (const char* ext : kLiggghtsExtensions) outputs.push_back({"--liggghts", o->liggghts + ext});
    refuse_output_over_input({{"--in", o->in}, {"--image", o->image}, {"--spectrum", o->spec.spectrum_file}}, outputs);
    run(*o);
  });
}

}  // namespace fdem::cli
