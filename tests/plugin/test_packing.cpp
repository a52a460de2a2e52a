#include "test_packing.h"

#include "core/polygon.h"

#include <nlohmann/json.hpp>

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

}  // namespace

void write_dimer_packing(const std::string& dir, const DimerLattice& L, double lx, double ly,
                         const std::vector<PlacedDimer>& placed) {
  std::filesystem::create_directories(dir);
  const PolygonProperties props = polygon_properties(dimer_outline(L.radius, L.half_gap));
  const RigidBodyProperties body = prism_properties(props, L.thickness, L.density);
  std::ofstream grains(dir + "/grains.csv"), circles(dir + "/circles.csv");
  grains.precision(17);
  circles.precision(17);
  grains << "id,x,y,theta,r0,area,mass,inertia\n";
  circles << "id,x,y,r\n";
  for (std::size_t id = 0; id < placed.size(); ++id) {
    const PlacedDimer& g = placed[id];
    grains << id << ',' << g.x << ',' << g.y << ',' << g.theta << ',' << L.half_gap + L.radius
           << ',' << props.area << ',' << body.mass << ',' << body.inertia_zz << '\n';
    for (double sgn : {-1.0, 1.0})
      circles << id << ',' << g.x + sgn * L.half_gap * std::cos(g.theta) << ','
              << g.y + sgn * L.half_gap * std::sin(g.theta) << ',' << L.radius << '\n';
  }
  nlohmann::json meta = {{"Lx", lx}, {"Ly", ly}, {"thickness", L.thickness},
                         {"density", L.density}, {"n_grains", placed.size()},
                         {"generator", "tests/plugin dimer lattice"}};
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
  nlohmann::json meta = {{"Lx", lx}, {"Ly", ly}, {"thickness", thickness},
                         {"density", density}, {"n_grains", discs.size()},
                         {"generator", "tests/plugin discs"}};
  std::ofstream(dir + "/packing.json") << meta.dump(2) << '\n';
  if (!grains || !circles) throw std::runtime_error("write_disc_packing: cannot write " + dir);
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
