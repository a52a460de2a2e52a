// fourier_gen pack: a Fourier–Voronoi packing folder (docs/formats.md "Packing folder").
#include "core/fourier_spectrum.h"
#include "fourier_gen/cli_commands.h"
#include "fourier_gen/cli_output.h"
#include "fourier_gen/cli_spectrum_options.h"
#include "fourier_gen/interrupt.h"
#include "fourier_gen/limits.h"
#include "fourier_gen/matched_grains.h"
#include "fourier_gen/odec.h"
#include "fourier_gen/packing.h"
#include "fourier_gen/packing_stats.h"
#include "fourier_gen/packing_writer.h"
#include "fourier_gen/shape_summary.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace fdem::cli {

namespace {

struct Opts {
  PackParams pack;
  SpectrumOptions spec;
  OdecParams odec;
  double max_shape_loss = 1.0;
  std::string out, match;
  bool force = false;
};

// The mean r0 of a matched packing: the middle of pack's default range, the rows' sizes
// (in the image's units) giving only its spread.
const double kMatchedMeanRadius = 0.5 * (PackParams{}.r_min + PackParams{}.r_max);

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void run(Opts& o) {
  // Fail before the work, not after it, when the output cannot be written.
  check_packing_target(o.out, o.force);
  // SIGINT / SIGTERM from here on: the loops below stop and the temporary folder goes.
  install_interrupt_handlers();
  for (const std::string& line : remove_stale_packing_temporaries(o.out)) std::cerr << "pack: " << line << "\n";
  check_odec_params(o.odec);
  PackParams& p = o.pack;
  std::optional<MatchRows> rows;
  RadiusRange range;
  if (o.match.empty()) {
    if (!o.spec.given()) throw CLI::RequiredError("--d3, --sand, --spectrum or --match");
    p.spectrum = o.spec.spectrum();
    p.n_points = o.spec.contour_points(p.spectrum);
  } else {
    rows = read_match_rows(o.match);
    p.grain_spectra = draw_grain_spectra(*rows, p.n, p.seed);
    p.polar_centre_at_centroid = true;
    range = matched_radius_range(*rows, kMatchedMeanRadius);
    p.r_min = range.min;
    p.r_max = range.max;
    p.spectrum = mean_spectrum(p.grain_spectra);
    // Enough points for the roughest grain's spectrum.
    p.n_points = o.spec.contour_points(*std::max_element(
        p.grain_spectra.begin(), p.grain_spectra.end(),
        [](const Spectrum& a, const Spectrum& b) { return highest_mode(a) < highest_mode(b); }));
  }

  const auto t0 = std::chrono::steady_clock::now();
  PackedSample s = generate_packing(p);
  const double t_pack = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const double shape_loss_max = cluster_packing(s, o.odec, o.max_shape_loss);
  const double t_odec = seconds_since(t1);

  std::vector<double> r0, fill;
  double area = 0;
  int clipped = 0, redrawn = 0;
  std::vector<double> n_circles;
  std::vector<ShapeIndices> shapes;
  for (const PackedGrain& g : s.grains) {
    shapes.push_back(g.indices);
    r0.push_back(g.r0);
    fill.push_back(g.area / g.cell_area);
    area += g.area;
    clipped += g.r0_fit > p.r_max;
    redrawn += g.redraws > 0;
    n_circles.push_back(static_cast<double>(g.circles.size()));
  }
  const double phi = area / (s.L * s.L);
  const bool mono = p.r_max <= p.r_min;
  const Distribution rd = distribution(r0, mono ? p.r_min * 0.99 : p.r_min, mono ? p.r_min * 1.01 : p.r_max, 10);
  const Distribution fd = distribution(fill, 0.0, 1.0, 20);
  const Distribution cd = distribution(n_circles, 0.0, std::max(1.0, *std::max_element(n_circles.begin(), n_circles.end())), 10);

  nlohmann::json meta;
  meta["seed"] = p.seed;
  if (rows)
    meta["spectrum"] = {{"source", "match"}, {"file", o.match}, {"n_max", rows->n_max}, {"D", p.spectrum.D}};
  else
    meta["spectrum"] = o.spec.record(p.spectrum);
  meta["odec"] = {{"d_min", o.odec.d_min}, {"r_min", o.odec.r_min}, {"p_max", o.odec.p_max},
                  {"seed", "packing seed + grain id"}};
  meta["generator"] = {{"radius_min", p.r_min}, {"radius_max", p.r_max}, {"box_requested", p.box},
                       {"clearance", p.clearance}, {"hard_core", p.hard_core},
                       {"lloyd_iterations", p.lloyd_iterations}, {"n_angles", p.n_angles},
                       {"n_points", p.n_points}, {"redraw_quantile", p.redraw_quantile},
                       {"max_redraws", p.max_redraws}};
  meta["stats"] = {{"solid_fraction", phi}, {"cell_fill", to_json(fd)}, {"r0", to_json(rd)},
                   {"clipped_at_radius_max", clipped}, {"phases_redrawn", redrawn},
                   {"circles_per_grain", to_json(cd)}, {"shape_loss_max", shape_loss_max},
                   {"shape_indices", shape_summary_json(shapes)}};
  std::string match_report;
  if (rows) {
    const std::vector<MatchTest> tests = compare_with_rows(*rows, s);
    meta["match"] = match_json(*rows, range, kMatchedMeanRadius, tests);
    match_report = match_text(*rows, range, kMatchedMeanRadius, tests);
  }
  const auto t2 = std::chrono::steady_clock::now();
  write_packing_folder(s, meta, o.out, o.force);
  const double t_write = seconds_since(t2);

  std::cout << fmt::format("pack: {} grains in a periodic {:.6g} x {:.6g} m box -> {}\n", s.grains.size(), s.L, s.L, o.out)
            << fmt::format("solid fraction {:.4f} (sum of contour areas / box area)\n", phi)
            << fmt::format("per-cell fill (grain area / Voronoi cell area): min {:.3f} mean {:.3f} max {:.3f}\n", fd.min,
                           fd.mean, fd.max)
            << fmt::format("r0 (mm): min {:.4f} mean {:.4f} max {:.4f} std {:.4f}; {} grains capped at r_max, {} with "
                           "redrawn phases\n",
                           rd.min * 1e3, rd.mean * 1e3, rd.max * 1e3, rd.std * 1e3, clipped, redrawn)
            << "r0 histogram (mm):\n"
            << histogram_text(rd, 1e3)
            << fmt::format("ODEC circles per grain: min {:.0f} mean {:.2f} max {:.0f}; largest shape loss {:.3f} "
                           "(Hausdorff error / departure from a disc)\n", cd.min, cd.mean, cd.max, shape_loss_max)
            << shape_summary_text(shapes) << match_report
            << fmt::format("time: tessellation+fit {:.2f} s, ODEC {:.2f} s, writing {:.2f} s\n", t_pack, t_odec, t_write);
}

}  // namespace

void add_pack_command(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "pack", "Fourier-Voronoi packing: one Fourier grain per periodic Voronoi cell, ODEC-clustered, "
              "written as a packing folder (docs/formats.md)");
  cmd->add_option("--n", o->pack.n, fmt::format("number of grains (at most {})", limits::kMaxGrains))
      ->check(count_up_to(limits::kMaxGrains, "the documented limit of grains per packing, docs/formats.md"))
      ->capture_default_str();
  o->spec.add_to(cmd, true);
  // A packing's r0 comes from the cells (--radius-min/--radius-max), not from --r0.
  cmd->remove_option(o->spec.r0_opt);
  CLI::Option* match =
      cmd->add_option("--match", o->match,
                      fmt::format("per-grain CSV of traced grains (analyze --image --grains): every grain takes the "
                                  "D2..D<nmax> of a row drawn at random (merged rows left out), and r0 spans the rows' "
                                  "r0/mean range about {:g} mm; the report gives a KS test per descriptor (instead of "
                                  "--d3, --sand or --spectrum)", kMatchedMeanRadius * 1e3))
          ->check(CLI::ExistingFile);
  for (CLI::Option* other : {o->spec.d3_opt, o->spec.sand_opt, o->spec.file_opt, o->spec.d2_opt, o->spec.d8_opt,
                             o->spec.tail_opt, o->spec.decay_low_opt, o->spec.decay_high_opt, cmd->get_option("--nmax")}) {
    match->excludes(other);
    other->excludes(match);
  }
  cmd->add_option("--seed", o->pack.seed, "seed of seeds and phases")->check(seed())->capture_default_str();
  cmd->add_option("--out", o->out, "packing folder to create (its parent folder must exist)")->required();
  cmd->add_flag("--force", o->force, "replace an existing packing folder (only a folder written by pack, holding nothing else)");
  for (CLI::Option* radius :
       {cmd->add_option("--radius-min", o->pack.r_min, "smallest grain r0 (m)")->check(length_m())->capture_default_str(),
        cmd->add_option("--radius-max", o->pack.r_max, "largest grain r0 (m); grains that could be larger are capped")
            ->check(length_m())->capture_default_str()}) {
    match->excludes(radius);  // the rows' size spread sets the range
    radius->excludes(match);
  }
  cmd->add_option("--box", o->pack.box, "side of the square box (m); default: chosen so the smallest grain is radius-min")
      ->check(length_m_or_zero())->capture_default_str();
  cmd->add_option("--clearance", o->pack.clearance, "gap between a grain and its cell boundary (× r0)")
      ->capture_default_str();
  cmd->add_option("--lloyd", o->pack.lloyd_iterations, "Lloyd relaxation steps of the seeds")->capture_default_str();
  cmd->add_option("--hard-core", o->pack.hard_core, "hard-core distance of the initial seeds (× sqrt(mean cell area))")
      ->capture_default_str();
  cmd->add_option("--angles", o->pack.n_angles, "orientations scanned per grain before refinement")->capture_default_str();
  cmd->add_option("--redraw-quantile", o->pack.redraw_quantile,
                  "grains fitting worse than this quantile get new phases (0 = never)")->capture_default_str();
  cmd->add_option("--max-redraws", o->pack.max_redraws, "phase redraws per grain at most")->capture_default_str();
  cmd->add_option("--thickness", o->pack.thickness, "quasi-2D thickness t (m)")->check(length_m())->capture_default_str();
  cmd->add_option("--density", o->pack.density, "grain density (kg/m^3)")->check(positive("kg/m^3"))->capture_default_str();
  cmd->add_option("--d-min", o->odec.d_min, "ODEC covered-band width d_min (× r0)")->capture_default_str();
  cmd->add_option("--r-min", o->odec.r_min, "ODEC smallest circle radius R_min (× r0)")->capture_default_str();
  cmd->add_option("--p-max", o->odec.p_max, "ODEC largest uncovered fraction of contour points")->capture_default_str();
  cmd->add_option("--max-shape-loss", o->max_shape_loss,
                  "refuse a packing in which a grain's circles are further from its contour (Hausdorff) than this "
                  "fraction of the grain's departure from a disc (too few circles to keep the shape)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->callback([o] { run(*o); });
}

}  // namespace fdem::cli
