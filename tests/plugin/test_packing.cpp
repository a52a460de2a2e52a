#include "test_packing.h"

#include "core/grain_template_library.h"
#include "core/polygon.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

namespace fdem::test {

namespace {

// Outline of the union of the two discs, star-shaped about the centroid (the origin).
Polygon dimer_outline(double r, double a) {
  const int n = 720;
  Polygon poly;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * M_PI * i / n;
    const double s = std::sin(t), c = std::cos(t);
    const double root = std::sqrt(r * r - a * a * s * s);
    const double rho = std::max(a * c + root, -a * c + root);
    poly.emplace_back(rho * c, rho * s);
  }
  return poly;
}

// packing.json of a hand-made folder: no contours.csv, no template library (both
// optional unless listed, docs/formats.md), so not tested for overlaps: discs may be
// placed in contact on purpose.
nlohmann::json packing_json(double lx, double ly, double thickness, double density, std::size_t n,
                            const std::string& generator) {
  return {{"format", "fdem_packing"}, {"format_version", 1}, {"Lx", lx}, {"Ly", ly},
          {"thickness", thickness}, {"density", density}, {"n_grains", n},
          {"generator", generator},
          {"files", {{"grains", "grains.csv"}, {"circles", "circles.csv"}}}};
}

}  // namespace

void write_dimer_packing(const std::string& dir, const DimerLattice& L, double lx, double ly,
                         const std::vector<PlacedDimer>& placed) {
  std::filesystem::create_directories(dir);
  const Polygon outline = dimer_outline(L.radius, L.half_gap);
  const PolygonProperties props = polygon_properties(outline);
  const RigidBodyProperties body = prism_properties(props, L.thickness, L.density);
  double r0 = 0.0;  // mean polar radius of the outline (its vertices are equally spaced in angle)
  for (const Vec2& v : outline) r0 += v.norm() / static_cast<double>(outline.size());
  std::ofstream grains(dir + "/grains.csv"), circles(dir + "/circles.csv");
  grains.precision(17);
  circles.precision(17);
  grains << "id,x,y,theta,r0,area,mass,inertia\n";
  circles << "id,x,y,r\n";
  for (std::size_t id = 0; id < placed.size(); ++id) {
    const PlacedDimer& g = placed[id];
    grains << id << ',' << g.x << ',' << g.y << ',' << g.theta << ',' << r0
           << ',' << props.area << ',' << body.mass << ',' << body.inertia_zz << '\n';
    for (double sgn : {-1.0, 1.0})
      circles << id << ',' << g.x + sgn * L.half_gap * std::cos(g.theta) << ','
              << g.y + sgn * L.half_gap * std::sin(g.theta) << ',' << L.radius << '\n';
  }
  nlohmann::json meta = packing_json(lx, ly, L.thickness, L.density, placed.size(),
                                     "tests/plugin dimer lattice");
  std::ofstream(dir + "/packing.json") << meta.dump(2) << '\n';
  if (!grains || !circles) throw std::runtime_error("write_dimer_packing: cannot write " + dir);
}

void write_disc_packing(const std::string& dir, double lx, double ly,
                        const std::vector<PlacedDisc>& discs, double thickness, double density) {
  std::filesystem::create_directories(dir);
  std::ofstream grains(dir + "/grains.csv"), circles(dir + "/circles.csv");
  grains.precision(17);
  circles.precision(17);
  grains << "id,x,y,theta,r0,area,mass,inertia\n";
  circles << "id,x,y,r\n";
  for (std::size_t id = 0; id < discs.size(); ++id) {
    const PlacedDisc& d = discs[id];
    const double area = M_PI * d.r * d.r, mass = area * thickness * density;
    grains << id << ',' << d.x << ',' << d.y << ",0," << d.r << ',' << area << ',' << mass << ','
           << 0.5 * mass * d.r * d.r << '\n';
    circles << id << ',' << d.x << ',' << d.y << ',' << d.r << '\n';
  }
  nlohmann::json meta = packing_json(lx, ly, thickness, density, discs.size(), "tests/plugin discs");
  std::ofstream(dir + "/packing.json") << meta.dump(2) << '\n';
  if (!grains || !circles) throw std::runtime_error("write_disc_packing: cannot write " + dir);
}

void write_clump_packing(const std::string& dir, double lx, double ly,
                         const std::vector<PlacedClump>& clumps, double thickness, double density) {
  for (std::size_t id = 0; id < clumps.size(); ++id) {
    const std::vector<Circle>& cs = clumps[id].circles;
    double area = 0.0, scale = 0.0;
    Vec2 moment(0.0, 0.0);
    for (std::size_t k = 0; k < cs.size(); ++k) {
      area += M_PI * cs[k].r * cs[k].r;
      moment += M_PI * cs[k].r * cs[k].r * cs[k].c;
      scale = std::max(scale, cs[k].c.norm() + cs[k].r);
      for (std::size_t j = 0; j < k; ++j)
        if ((cs[k].c - cs[j].c).norm() < cs[k].r + cs[j].r)
          throw std::invalid_argument("write_clump_packing: circles " + std::to_string(j) +
                                      " and " + std::to_string(k) + " of clump " +
                                      std::to_string(id) + " overlap");
    }
    if (cs.empty() || (moment / area).norm() > 1e-12 * scale)
      throw std::invalid_argument("write_clump_packing: clump " + std::to_string(id) +
                                  " has no circles, or their area centroid is not the origin");
  }
  std::filesystem::create_directories(dir);
  std::ofstream grains(dir + "/grains.csv"), circles(dir + "/circles.csv");
  grains.precision(17);
  circles.precision(17);
  grains << "id,x,y,theta,r0,area,mass,inertia\n";
  circles << "id,x,y,r\n";
  for (std::size_t id = 0; id < clumps.size(); ++id) {
    const PlacedClump& g = clumps[id];
    double area = 0.0, inertia = 0.0;
    for (const Circle& k : g.circles) {
      const double a = M_PI * k.r * k.r;
      area += a;
      inertia += a * thickness * density * (0.5 * k.r * k.r + k.c.squaredNorm());
    }
    grains << id << ',' << g.x << ',' << g.y << ',' << g.theta << ',' << std::sqrt(area / M_PI)
           << ',' << area << ',' << area * thickness * density << ',' << inertia << '\n';
    const double c = std::cos(g.theta), s = std::sin(g.theta);
    for (const Circle& k : g.circles)
      circles << id << ',' << g.x + c * k.c.x() - s * k.c.y() << ','
              << g.y + s * k.c.x() + c * k.c.y() << ',' << k.r << '\n';
  }
  nlohmann::json meta =
      packing_json(lx, ly, thickness, density, clumps.size(), "tests/plugin clumps");
  std::ofstream(dir + "/packing.json") << meta.dump(2) << '\n';
  if (!grains || !circles) throw std::runtime_error("write_clump_packing: cannot write " + dir);
}

Polygon square_outline(double half) {
  return {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
}

void write_polygon_packing(const std::string& dir, double lx, double ly,
                           const std::vector<PlacedPolygon>& placed, double thickness,
                           double density) {
  std::filesystem::create_directories(dir);
  std::ofstream grains(dir + "/grains.csv"), contours(dir + "/contours.csv"),
      circles(dir + "/circles.csv");
  for (std::ofstream* f : {&grains, &contours, &circles}) f->precision(17);
  grains << "id,x,y,theta,r0,area,mass,inertia\n";
  contours << "id,x,y\n";
  circles << "id,x,y,r\n";
  std::vector<TemplateEntry> library;
  for (std::size_t id = 0; id < placed.size(); ++id) {
    const PlacedPolygon& g = placed[id];
    double r0 = 0.0;
    for (const Vec2& v : g.outline) r0 += v.norm() / static_cast<double>(g.outline.size());
    const TemplateEntry e = make_template_entry(static_cast<int>(id), g.outline, r0, g.circles,
                                                thickness, density);
    grains << id << ',' << g.x << ',' << g.y << ',' << g.theta << ',' << r0 << ',' << e.area << ','
           << e.body.mass << ',' << e.body.inertia_zz << '\n';
    const double c = std::cos(g.theta), s = std::sin(g.theta);
    for (const Vec2& v : g.outline)
      contours << id << ',' << g.x + c * v.x() - s * v.y() << ',' << g.y + s * v.x() + c * v.y() << '\n';
    for (const Circle& k : g.circles)
      circles << id << ',' << g.x + c * k.c.x() - s * k.c.y() << ',' << g.y + s * k.c.x() + c * k.c.y()
              << ',' << k.r << '\n';
    library.push_back(e);
  }
  write_template_library(dir + "/template_library.txt", library);
  nlohmann::json meta = packing_json(lx, ly, thickness, density, placed.size(), "tests/plugin polygons");
  meta["files"]["contours"] = "contours.csv";
  meta["files"]["template_library"] = "template_library.txt";
  std::ofstream(dir + "/packing.json") << meta.dump(2) << '\n';
  if (!grains || !contours || !circles)
    throw std::runtime_error("write_polygon_packing: cannot write " + dir);
}

int write_dimer_packing(const std::string& dir, const DimerLattice& L) {
  std::mt19937_64 rng(L.seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::vector<PlacedDimer> placed;
  for (int j = 0; j < L.ny; ++j)
    for (int i = 0; i < L.nx; ++i)
      placed.push_back({(i + 0.5) * L.spacing, (j + 0.5) * L.spacing, angle(rng)});
  write_dimer_packing(dir, L, L.nx * L.spacing, L.ny * L.spacing, placed);
  return static_cast<int>(placed.size());
}

}  // namespace fdem::test
