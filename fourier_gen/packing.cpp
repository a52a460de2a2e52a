#include "fourier_gen/packing.h"

#include "core/periodic.h"
#include "fourier_gen/grain_fitting.h"
#include "fourier_gen/interrupt.h"
#include "fourier_gen/periodic_voronoi.h"
#include "fourier_gen/seed_process.h"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdem {

namespace {

// Independent stream per (grain, draw), so a grain's phases depend neither on the order
// grains are processed nor on how many draws other grains needed.
std::mt19937_64 grain_rng(std::uint64_t seed, int grain, int draw) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(grain), static_cast<std::uint32_t>(draw), 0x9e3779b9u};
  return std::mt19937_64(seq);
}

struct Trial {
  GrainShape shape;
  Polygon unit_polar;  // contour for r0 = 1 about the polar centre
  GrainFit fit;
};

// Sets g's D_1, δ_1 so that the area centroid of its contour (n_points, r0 = 1) is the
// polar centre. Adding D_1 cos(θ − δ_1) moves the contour by D_1 (cos δ_1, sin δ_1) to
// first order, so subtracting the centroid from that vector converges: the offset falls
// by about the factor Σ D_n per step, below 1e-12 in a few.
void centre_on_centroid(GrainShape& g, int n_points) {
  for (int step = 0; step < 20; ++step) {
    const Vec2 c = polygon_properties(grain_contour_polar(g, 1.0, n_points)).centroid;
    if (c.norm() < 1e-12) return;
    const Vec2 d = g.spectrum.D[1] * Vec2(std::cos(g.phase[1]), std::sin(g.phase[1])) - c;
    g.spectrum.D[1] = d.norm();
    g.phase[1] = std::atan2(d.y(), d.x());
  }
}

Trial try_grain(const PackParams& p, const VoronoiCell& cell, int grain, int draw) {
  auto rng = grain_rng(p.seed, grain, draw);
  Trial t;
  t.shape = random_grain_shape(p.spectrum_of(grain), rng);
  try {
    if (p.polar_centre_at_centroid) centre_on_centroid(t.shape, p.n_points);
    t.unit_polar = grain_contour_polar(t.shape, 1.0, p.n_points);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format(
        "pack: grain {} (draw {}): the spectrum gives a grain that is not star-shaped and simple "
        "(reduce D3/D2/tail so that sum D_n < 1): {}", grain, draw, e.what()));
  }
  t.fit = fit_grain_in_cell(t.unit_polar, cell, p.clearance, p.n_angles);
  return t;
}

// Throws std::invalid_argument "pack: OPTION = VALUE must be NEED" unless `ok`.
void require(bool ok, const char* option, double value, const char* need) {
  if (!ok) throw std::invalid_argument(fmt::format("pack: {} = {} must be {}", option, value, need));
}

void check_params(const PackParams& p) {
  require(p.n >= 1, "--n", p.n, ">= 1");
  if (!(p.r_min > 0) || !(p.r_max >= p.r_min) || !std::isfinite(p.r_max))
    throw std::invalid_argument(fmt::format(
        "pack: impossible radius range [r_min, r_max] = [{}, {}] m (need 0 < r_min <= r_max)", p.r_min, p.r_max));
  require(p.box >= 0, "--box", p.box, ">= 0");
  require(p.clearance >= 0 && p.clearance < 0.5, "--clearance", p.clearance, "in [0, 0.5)");
  require(p.thickness > 0, "--thickness", p.thickness, "> 0");
  require(p.density > 0, "--density", p.density, "> 0");
  require(p.hard_core >= 0, "--hard-core", p.hard_core, ">= 0");
  require(p.lloyd_iterations >= 0, "--lloyd", p.lloyd_iterations, ">= 0");
  require(p.n_angles >= 1, "--angles", p.n_angles, ">= 1");
  require(p.n_points >= 8, "--points", p.n_points, ">= 8");
  if (p.grain_spectra.empty()) {
    require_valid_for_random_phases(p.spectrum);
    require_contour_points(p.spectrum, p.n_points, "pack: --points");
  } else {
    if (p.grain_spectra.size() != static_cast<std::size_t>(p.n))
      throw std::invalid_argument(
          fmt::format("pack: {} grain spectra for --n = {} grains", p.grain_spectra.size(), p.n));
    for (int i = 0; i < p.n; ++i) try {
        require_valid_for_random_phases(p.grain_spectra[i]);
        require_contour_points(p.grain_spectra[i], p.n_points, "pack: --points");
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(fmt::format("pack: the spectrum of grain {}: {}", i, e.what()));
      }
  }
  require(p.max_redraws >= 0, "--max-redraws", p.max_redraws, ">= 0");
  require(p.redraw_quantile >= 0 && p.redraw_quantile < 1, "--redraw-quantile", p.redraw_quantile, "in [0, 1)");
}

// Seeds (hard-core process, then Lloyd relaxation) and their periodic Voronoi cells in
// the box [0, Lu)²; the seed stream depends only on p.seed.
std::vector<VoronoiCell> tessellation(const PackParams& p, double Lu) {
  std::vector<Vec2> seeds;
  {
    std::seed_seq seq{static_cast<std::uint32_t>(p.seed), static_cast<std::uint32_t>(p.seed >> 32), 0x5eedu};
    std::mt19937_64 rng(seq);
    seeds = hard_core_points(p.n, Lu, p.hard_core, rng);
  }
  lloyd_relax(seeds, Lu, p.lloyd_iterations);
  return periodic_voronoi(seeds, Lu);
}

// First draw (draw 0) of every grain, fitted in its cell.
std::vector<Trial> first_draws(const PackParams& p, const std::vector<VoronoiCell>& cells) {
  std::vector<Trial> trials;
  trials.reserve(p.n);
  for (int i = 0; i < p.n; ++i) {
    throw_if_interrupted();
    trials.push_back(try_grain(p, cells[i], i, 0));
  }
  return trials;
}

// Fit (unit box) below which a grain gets new phases: r_min in unit-box size when a box
// is given (it fixes the scale, box / Lu), else the redraw_quantile of the first fits.
double redraw_floor(const PackParams& p, const std::vector<Trial>& trials, double Lu) {
  if (p.box > 0) return p.r_min / (p.box / Lu);
  std::vector<double> fits;
  for (const auto& t : trials) fits.push_back(t.fit.scale);
  const auto k = static_cast<std::size_t>(p.redraw_quantile * (fits.size() - 1));
  std::nth_element(fits.begin(), fits.begin() + k, fits.end());
  return fits[k];
}

// New phases (draws 1..max_redraws) for the grains that fit below floor_unit, keeping the
// best draw; returns the number of draws tried per grain. New phases cannot change a
// disc, so a grain whose spectrum is a disc's tries none.
std::vector<int> redraw_small_grains(const PackParams& p, const std::vector<VoronoiCell>& cells,
                                     std::vector<Trial>& trials, double floor_unit) {
  std::vector<int> redraws(p.n, 0);
  for (int i = 0; i < p.n; ++i, throw_if_interrupted())
    for (int d = 1; d <= p.max_redraws && trials[i].fit.scale < floor_unit && highest_mode(p.spectrum_of(i)) > 0; ++d) {
      Trial t = try_grain(p, cells[i], i, d);
      redraws[i] = d;
      if (t.fit.scale > trials[i].fit.scale) trials[i] = std::move(t);
    }
  return redraws;
}

// Unit box → metres: a given box fixes the scale (and must fit the worst grain at r_min);
// otherwise the smallest fit becomes r_min.
double box_scale(const PackParams& p, const std::vector<Trial>& trials, double Lu) {
  double min_fit = trials[0].fit.scale;
  int worst = 0;
  for (int i = 0; i < p.n; ++i)
    if (trials[i].fit.scale < min_fit) { min_fit = trials[i].fit.scale; worst = i; }
  if (p.box <= 0) return p.r_min / min_fit;
  const double scale = p.box / Lu;
  if (min_fit * scale < p.r_min)
    throw std::invalid_argument(fmt::format(
        "pack: --n = {} is too large for the domain --box = {} m: grain {} fits only r0 = {:.4g} mm < r_min = {:.4g} mm "
        "(mean cell area {:.4g} mm²); use a larger box or fewer grains",
        p.n, p.box, worst, min_fit * scale * 1e3, p.r_min * 1e3, scale * scale * 1e6));
  return scale;
}

// The grain of a fitted trial (after `redraws` new draws) in a box of side L = Lu·scale:
// size, mass properties, and its contour in the grain frame (origin at the centroid) and
// in the world.
PackedGrain assemble_grain(const PackParams& p, const Trial& t, const VoronoiCell& cell, int redraws, double scale,
                           double L) {
  PackedGrain g;
  g.shape = t.shape;
  g.seed = cell.seed * scale;
  g.theta = t.fit.alpha;
  g.r0_fit = t.fit.scale * scale;
  g.r0 = std::min(g.r0_fit, p.r_max);
  g.redraws = redraws;
  // The polar centre sits on the seed; the grain frame has its origin at the centroid.
  Polygon polar = t.unit_polar;
  for (Vec2& v : polar) v *= g.r0;
  const PolygonProperties props = polygon_properties(polar);
  g.frame_contour = polar;
  for (Vec2& v : g.frame_contour) v -= props.centroid;
  const RigidBodyProperties body = prism_properties(props, p.thickness, p.density);
  g.area = props.area;
  g.mass = body.mass;
  g.inertia = body.inertia_zz;
  g.indices = shape_indices(g.frame_contour);
  const Eigen::Rotation2Dd R(g.theta);
  const Vec2 c = g.seed + R * props.centroid;
  g.centroid = {wrap_periodic(c.x(), L), wrap_periodic(c.y(), L)};
  g.world_contour.reserve(g.frame_contour.size());
  for (const Vec2& v : g.frame_contour) g.world_contour.push_back(R * v + g.centroid);
  g.cell_area = polygon_properties(cell.polygon).area * scale * scale;
  return g;
}

}  // namespace

PackedSample generate_packing(const PackParams& p) {
  check_params(p);
  // Everything is built in a box of unit mean cell area, then scaled: a fit scales
  // linearly with the tessellation, so the scale can be chosen after fitting.
  const double Lu = std::sqrt(static_cast<double>(p.n));
  const std::vector<VoronoiCell> cells = tessellation(p, Lu);
  std::vector<Trial> trials = first_draws(p, cells);
  // Grains below a floor get new phases before the scale is chosen, so that one awkward
  // grain does not shrink the whole sample (or fail a given box).
  const double floor_unit = redraw_floor(p, trials, Lu);
  const std::vector<int> redraws = redraw_small_grains(p, cells, trials, floor_unit);
  const double scale = box_scale(p, trials, Lu);

  PackedSample out;
  out.L = Lu * scale;
  out.thickness = p.thickness;
  out.density = p.density;
  out.grains.reserve(p.n);
  for (int i = 0; i < p.n; ++i) out.grains.push_back(assemble_grain(p, trials[i], cells[i], redraws[i], scale, out.L));
  return out;
}

double cluster_packing(PackedSample& s, const OdecParams& p, double max_shape_loss) {
  // The Hausdorff distance needs only boundary samples: a coarse scanline keeps the
  // (unused) areas cheap.
  const QualityResolution res{1e-2, 5e-3};
  double worst = 0.0;
  for (std::size_t i = 0; i < s.grains.size(); ++i) {
    throw_if_interrupted();
    PackedGrain& g = s.grains[i];
    OdecParams pi = p;
    pi.seed = p.seed + i;
    g.circles = odec_cluster(g.frame_contour, g.r0, pi);
    const double departure = shape_departure(g.frame_contour, g.r0);
    if (departure < kDiscDeparture) continue;
    const double loss = require_shape_kept(odec_quality(g.frame_contour, g.r0, g.circles, res), departure,
                                           {max_shape_loss, 0.0}, p, fmt::format("pack: grain {}", i));
    worst = std::max(worst, loss);
  }
  return worst;
}

}  // namespace fdem
