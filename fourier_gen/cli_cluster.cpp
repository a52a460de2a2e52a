// fourier_gen cluster: ODEC circles for one contour file (--in) or for --count grains
// generated from a spectrum (batch mode, used by bench/bench_shapes.sh), with the
// quality of each cluster and the LIGGGHTS / template-library outputs.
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
#include "fourier_gen/cli_output.h"
#include "fourier_gen/limits.h"
#include "fourier_gen/cli_spectrum_options.h"
#include "fourier_gen/csv_io.h"
#include "fourier_gen/grain_files.h"
#include "fourier_gen/liggghts_template.h"
#include "fourier_gen/odec.h"

namespace fdem::cli {

namespace {

struct Opts {
  std::string in, out, library, report, liggghts;
  SpectrumOptions spec;
  int count = 0;
  std::uint64_t seed = 1;
  OdecParams odec;
  double thickness = kDefaultThickness, density = kDefaultDensity;
  bool quality = true;
};

// The files of --liggghts PREFIX: PREFIX.spheres and PREFIX.fix.
constexpr const char* kLiggghtsExtensions[] = {".spheres", ".fix"};

struct Grain {
  Polygon contour;  // grain frame
  double r0;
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
  if (!o.in.empty()) {
    Polygon c = read_contour_csv(o.in);
    grains.push_back({c, o.spec.r0_opt->count() > 0 ? o.spec.r0 : analyze_contour(c).r0});
  } else {
    const Spectrum s = o.spec.spectrum();
    std::mt19937_64 rng(o.seed);
    for (int k = 0; k < o.count; ++k)
      grains.push_back({grain_contour(random_grain_shape(s, rng), o.spec.r0, o.spec.n_points), o.spec.r0});
  }
  std::vector<std::vector<Circle>> clusters;
  for (std::size_t k = 0; k < grains.size(); ++k) {
    OdecParams p = o.odec;
    p.seed = o.seed + k;
    clusters.push_back(odec_cluster(grains[k].contour, grains[k].r0, p));
  }
  const double t_cluster = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Quality first: a cluster whose circles leave the contour is refused before any
  // output is written.
  std::vector<OdecQuality> q;
  double t_quality = 0.0;
  if (o.quality) {
    const auto t1 = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < grains.size(); ++k) q.push_back(odec_quality(grains[k].contour, grains[k].r0, clusters[k]));
    t_quality = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    for (std::size_t k = 0; k < q.size(); ++k)
      require_circles_inside(q[k], o.in.empty() ? fmt::format("generated grain {}", k) : o.in);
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
      rows.push_back({double(k), double(q[k].n_circles), q[k].coverage, q[k].outside_area, q[k].hausdorff, q[k].max_protrusion});
    write_csv(o.report, {"grain", "n_circles", "coverage", "outside_area", "hausdorff_r0", "max_protrusion_r0"}, rows);
  }
  auto mean = [&](auto f) { double s = 0; for (const auto& x : q) s += f(x); return s / q.size(); };
  auto max = [&](auto f) { double s = -INFINITY; for (const auto& x : q) s = std::max(s, f(x)); return s; };
  fmt::print("grains {} generate+cluster_s {:.3f} quality_s {:.3f}\n", grains.size(), t_cluster, t_quality);
  fmt::print("circles mean {:.2f} max {:.0f}\n", mean([](auto& x) { return double(x.n_circles); }), max([](auto& x) { return double(x.n_circles); }));
  fmt::print("coverage mean {:.5f} min {:.5f}\n", mean([](auto& x) { return x.coverage; }), -max([](auto& x) { return -x.coverage; }));
  fmt::print("outside_area mean {:.6f} max {:.6f}\n", mean([](auto& x) { return x.outside_area; }), max([](auto& x) { return x.outside_area; }));
  fmt::print("hausdorff_r0 mean {:.5f} max {:.5f}\n", mean([](auto& x) { return x.hausdorff; }), max([](auto& x) { return x.hausdorff; }));
  fmt::print("max_protrusion_r0 mean {:.6f} max {:.6f}\n", mean([](auto& x) { return x.max_protrusion; }), max([](auto& x) { return x.max_protrusion; }));
}

}  // namespace

void add_cluster_command(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "cluster",
      "fill grain contours with ODEC circles; prints circles per grain, area coverage, area "
      "outside the contour, Hausdorff distance and largest protrusion (relative to r0)");
  auto* in = cmd->add_option("--in", o->in, "contour CSV (x,y)")->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "circles CSV (x,y,r) in the frame of the input contour")->check(output_file());
  o->spec.add_to(cmd, false);
  o->spec.r0_opt->description("mean radius r0 (m); for --in, default: the contour's mean radius about its centroid");
  auto* count = cmd->add_option("--count", o->count, "batch mode: generate and cluster this many grains")
                    ->check(count_up_to(limits::kMaxGrains, "the documented limit of grains per run"))->excludes(in);
  in->excludes(o->spec.d3_opt)->excludes(o->spec.file_opt);
  cmd->add_option("--seed", o->seed, "seed (phases in batch mode; ODEC tie-breaking)")
      ->check(seed())->capture_default_str();
  cmd->add_option("--d-min", o->odec.d_min, "ODEC covered-band width d_min (× r0)")->capture_default_str();
  cmd->add_option("--r-min", o->odec.r_min, "ODEC smallest circle radius R_min (× r0)")->capture_default_str();
  cmd->add_option("--p-max", o->odec.p_max, "ODEC largest uncovered fraction of contour points")->capture_default_str();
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
    if (o->in.empty() && o->count == 0) throw CLI::RequiredError("--in or --count (with --d3/--spectrum)");
    if (o->count > 1 && !o->out.empty())
      throw CLI::ValidationError("--out", "writes one grain's circles; with --count > 1 use --library");
    std::vector<OptionFile> outputs{{"--out", o->out}, {"--library", o->library}, {"--report", o->report}};
    if (!o->liggghts.empty())
      for (const char* ext : kLiggghtsExtensions) outputs.push_back({"--liggghts", o->liggghts + ext});
    refuse_output_over_input({{"--in", o->in}, {"--spectrum", o->spec.spectrum_file}}, outputs);
    run(*o);
  });
}

}  // namespace fdem::cli
