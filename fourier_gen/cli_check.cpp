// fourier_gen check: the validation of a packing folder (core/packing_validation.h, the
// same as fdem/insert's: consistency of every file, exact overlap test of the contours,
// periodic images included), plus its solid fraction, radius distribution and
// orientation isotropy.
#include "core/atomic_file.h"
#include "core/overlap_check.h"
#include "core/packing_validation.h"
#include "fourier_gen/cli_commands.h"
#include "fourier_gen/cli_output.h"
#include "fourier_gen/packing_stats.h"
#include "fourier_gen/packing_writer.h"
#include "fourier_gen/shape_summary.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace fdem::cli {

namespace {

struct Opts {
  std::string dir, json;
};

void run(const Opts& o) {
  // The one validation of a packing folder, shared with fdem/insert: whatever it lists
  // makes check fail (and fdem/insert refuse the folder).
  const PackingCheck pc = check_packing(o.dir, {/*require_contours=*/true});
  const auto report_problems = [&] {
    std::cout << fmt::format("problems: {}\n", pc.problems.empty() ? std::string("none") : std::to_string(pc.problems.size()))
              << problems_text(pc.problems, 50);
  };
  const auto fail = [&] {
    throw std::runtime_error(fmt::format("check: {} problem{} in {} (listed above)", pc.problems.size(),
                                         pc.problems.size() == 1 ? "" : "s", o.dir));
  };
  const auto write_json = [&](nlohmann::json j) {
    if (o.json.empty()) return;
    j["problems"] = nlohmann::json::array();
    for (const PackingProblem& pr : pc.problems) j["problems"].push_back(pr.message());
    write_file_atomically(o.json, [&](std::ostream& out) { out << j.dump(2) << "\n"; });
  };
  const Packing& p = pc.packing;
  const std::size_t n = p.grains.size();
  if (!pc.readable || p.contours.size() != n) {
    std::cout << fmt::format("check: {}: cannot be checked further (no grains or no contours read)\n", o.dir);
    report_problems();
    write_json({{"n_grains", n}});
    fail();
  }
  double area = 0;
  std::vector<double> r0, axis, theta;
  std::vector<ShapeIndices> shapes;
  for (std::size_t i = 0; i < n; ++i) {
    area += p.grains[i].area;
    r0.push_back(p.grains[i].r0);
    theta.push_back(p.grains[i].theta);
    try {
      axis.push_back(principal_axis(p.contours[i]).angle);
      shapes.push_back(shape_indices(p.contours[i]));
    } catch (const std::exception&) {  // a degenerate contour, already a problem
    }
  }
  const auto& overlaps = pc.overlaps;
  std::vector<std::vector<Vec2>> cc(n);
  std::vector<std::vector<double>> cr(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const PackingCircle& c : p.circles[i]) {
      cc[i].emplace_back(c.x, c.y);
      cr[i].push_back(c.r);
    }
  double cmax = 0;
  for (const auto& v : cr)
    for (double r : v) cmax = std::max(cmax, r);
  // circle_overlaps needs circles small against the box (minimum image).
  const bool circles_tested = 4 * cmax < std::min(p.Lx, p.Ly);
  const CircleOverlaps co = circles_tested ? circle_overlaps(cc, cr, p.Lx, p.Ly) : CircleOverlaps{};
  const double phi = area / (p.Lx * p.Ly);
  const auto [rmin, rmax] = std::minmax_element(r0.begin(), r0.end());
  const double lo = p.meta.value("/generator/radius_min"_json_pointer, *rmin);
  const double hi = p.meta.value("/generator/radius_max"_json_pointer, *rmax);
  const Distribution rd = distribution(r0, lo, hi > lo ? hi : lo * 1.01, 10);
  const Isotropy iso_axis = axial_isotropy(axis), iso_theta = axial_isotropy(theta);

  std::cout << fmt::format("check: {}: {} grains, {} circles, box {:.6g} x {:.6g} m\n", o.dir, n,
                           [&] { std::size_t c = 0; for (const auto& v : p.circles) c += v.size(); return c; }(), p.Lx, p.Ly);
  report_problems();
  if (pc.contours_checked)
    std::cout << fmt::format("overlapping pairs (exact, periodic images included): {}\n", overlaps.size());
  else
    std::cout << "overlapping pairs: not tested (see the problems)\n";
  for (std::size_t k = 0; k < std::min<std::size_t>(overlaps.size(), 20); ++k)
    std::cout << fmt::format("  grains {} and {} (image of {} shifted by ({}, {}) box lengths)\n", overlaps[k].a,
                             overlaps[k].b, overlaps[k].b, overlaps[k].kx, overlaps[k].ky);
  if (circles_tested)
    std::cout << fmt::format("ODEC circles of different grains overlapping: {} pairs, deepest {:.3g} m "
                             "(initial contacts in LIGGGHTS; contours are what must not overlap)\n", co.pairs, co.max_depth);
  else
    std::cout << "ODEC circles of different grains overlapping: not counted (circles too large for the box)\n";
  std::cout << fmt::format("solid fraction {:.4f}\n", phi)
            << fmt::format("r0 (mm): min {:.4f} mean {:.4f} max {:.4f} std {:.4f}\n", rd.min * 1e3, rd.mean * 1e3,
                           rd.max * 1e3, rd.std * 1e3)
            << histogram_text(rd, 1e3)
            << fmt::format("orientation isotropy, major axes: a = {:.4f} (isotropic noise ~{:.4f}), direction {:.1f} deg, "
                           "Rayleigh p = {:.3g}\n",
                           iso_axis.a, iso_axis.a_isotropic_noise, iso_axis.direction * 180 / M_PI, iso_axis.rayleigh_p)
            << fmt::format("orientation isotropy, frame angle theta: a = {:.4f}, Rayleigh p = {:.3g}\n", iso_theta.a,
                           iso_theta.rayleigh_p);
  // Measured on contours.csv, so that a folder of any version is reported alike.
  if (!shapes.empty()) std::cout << shape_summary_text(shapes);
  nlohmann::json j = {{"n_grains", n}, {"overlaps", overlaps.size()},
                      {"circle_overlap_pairs", co.pairs}, {"circle_overlap_max_depth", co.max_depth}, {"solid_fraction", phi},
                      {"r0", to_json(rd)}, {"isotropy_major_axis", to_json(iso_axis)},
                      {"isotropy_theta", to_json(iso_theta)}};
  if (!shapes.empty()) j["shape_indices"] = shape_summary_json(shapes);
  for (const Overlap& ov : overlaps) j["overlap_pairs"].push_back({ov.a, ov.b, ov.kx, ov.ky});
  write_json(j);
  if (!pc.problems.empty()) fail();
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "check", "verify a packing folder: consistency of its files, exact overlap test (periodic images "
               "included), solid fraction, radius distribution, orientation isotropy; exit status 1 on any problem "
               "(fdem/insert refuses the same folders)");
  cmd->add_option("packing", o->dir, "packing folder")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--json", o->json, "also write the figures as JSON")->check(output_file());
  cmd->callback([o] {
    std::vector<OptionFile> inputs;
    for (const std::string& name : packing_file_names()) inputs.push_back({"packing", o->dir + "/" + name});
    refuse_output_over_input(inputs, {{"--json", o->json}});
    run(*o);
  });
}

}  // namespace fdem::cli
