// fourier_gen check: exact overlap test of a packing folder, periodic images included,
// plus its solid fraction, radius distribution and orientation isotropy.
#include "core/atomic_file.h"
#include "core/packing_reader.h"
#include "fourier_gen/cli_commands.h"
#include "fourier_gen/cli_output.h"
#include "fourier_gen/overlap_check.h"
#include "fourier_gen/packing_stats.h"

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
  const Packing p = read_packing(o.dir);
  const std::size_t n = p.grains.size();
  // The contours are the geometry that is checked: they must agree with grains.csv.
  double area = 0;
  std::vector<double> r0, axis, theta;
  for (std::size_t i = 0; i < n; ++i) {
    const PolygonProperties pp = polygon_properties(p.contours[i]);
    const PackingGrain& g = p.grains[i];
    if (!(pp.area > 0) || std::abs(pp.area - g.area) > 1e-6 * g.area)
      throw std::runtime_error(fmt::format("{}/contours.csv: grain {} contour area {} differs from grains.csv area {} "
                                           "(or is clockwise)", o.dir, i, pp.area, g.area));
    Vec2 d = pp.centroid - Vec2(g.x, g.y);
    d.x() -= p.Lx * std::round(d.x() / p.Lx);
    d.y() -= p.Ly * std::round(d.y() / p.Ly);
    if (d.norm() > 1e-6 * g.r0)
      throw std::runtime_error(fmt::format("{}/contours.csv: grain {} contour centroid is {} m from grains.csv (x, y)",
                                           o.dir, i, d.norm()));
    area += pp.area;
    r0.push_back(g.r0);
    theta.push_back(g.theta);
    axis.push_back(principal_axis(p.contours[i]).angle);
  }
  const auto overlaps = find_overlaps(p.contours, p.Lx, p.Ly);
  std::vector<std::vector<Vec2>> cc(n);
  std::vector<std::vector<double>> cr(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const PackingCircle& c : p.circles[i]) {
      cc[i].emplace_back(c.x, c.y);
      cr[i].push_back(c.r);
    }
  const CircleOverlaps co = circle_overlaps(cc, cr, p.Lx, p.Ly);
  const double phi = area / (p.Lx * p.Ly);
  const auto [rmin, rmax] = std::minmax_element(r0.begin(), r0.end());
  const double lo = p.meta.value("/generator/radius_min"_json_pointer, *rmin);
  const double hi = p.meta.value("/generator/radius_max"_json_pointer, *rmax);
  const Distribution rd = distribution(r0, lo, hi > lo ? hi : lo * 1.01, 10);
  const Isotropy iso_axis = axial_isotropy(axis), iso_theta = axial_isotropy(theta);

  std::cout << fmt::format("check: {}: {} grains, {} circles, box {:.6g} x {:.6g} m\n", o.dir, n,
                           [&] { std::size_t c = 0; for (const auto& v : p.circles) c += v.size(); return c; }(), p.Lx, p.Ly)
            << fmt::format("overlapping pairs (exact, periodic images included): {}\n", overlaps.size());
  for (std::size_t k = 0; k < std::min<std::size_t>(overlaps.size(), 20); ++k)
    std::cout << fmt::format("  grains {} and {} (image of {} shifted by ({}, {}) box lengths)\n", overlaps[k].a,
                             overlaps[k].b, overlaps[k].b, overlaps[k].kx, overlaps[k].ky);
  std::cout << fmt::format("ODEC circles of different grains overlapping: {} pairs, deepest {:.3g} m "
                           "(initial contacts in LIGGGHTS; contours are what must not overlap)\n", co.pairs, co.max_depth)
            << fmt::format("solid fraction {:.4f}\n", phi)
            << fmt::format("r0 (mm): min {:.4f} mean {:.4f} max {:.4f} std {:.4f}\n", rd.min * 1e3, rd.mean * 1e3,
                           rd.max * 1e3, rd.std * 1e3)
            << histogram_text(rd, 1e3)
            << fmt::format("orientation isotropy, major axes: a = {:.4f} (isotropic noise ~{:.4f}), direction {:.1f} deg, "
                           "Rayleigh p = {:.3g}\n",
                           iso_axis.a, iso_axis.a_isotropic_noise, iso_axis.direction * 180 / M_PI, iso_axis.rayleigh_p)
            << fmt::format("orientation isotropy, frame angle theta: a = {:.4f}, Rayleigh p = {:.3g}\n", iso_theta.a,
                           iso_theta.rayleigh_p);
  if (!o.json.empty()) {
    nlohmann::json j = {{"n_grains", n}, {"overlaps", overlaps.size()},
                        {"circle_overlap_pairs", co.pairs}, {"circle_overlap_max_depth", co.max_depth}, {"solid_fraction", phi},
                        {"r0", to_json(rd)}, {"isotropy_major_axis", to_json(iso_axis)},
                        {"isotropy_theta", to_json(iso_theta)}};
    for (const Overlap& ov : overlaps) j["overlap_pairs"].push_back({ov.a, ov.b, ov.kx, ov.ky});
    write_file_atomically(o.json, [&](std::ostream& out) { out << j.dump(2) << "\n"; });
  }
  if (!overlaps.empty())
    throw std::runtime_error(fmt::format("check: {} overlapping grain pairs in {}", overlaps.size(), o.dir));
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "check", "verify a packing folder: exact overlap test (periodic images included), solid fraction, "
               "radius distribution, orientation isotropy; exit status 1 if any grains overlap");
  cmd->add_option("packing", o->dir, "packing folder")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--json", o->json, "also write the figures as JSON")->check(output_file());
  cmd->callback([o] { run(*o); });
}

}  // namespace fdem::cli
