#include "fourier_gen/periodic_voronoi.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Periodic_2_Delaunay_triangulation_2.h>
#include <CGAL/Periodic_2_Delaunay_triangulation_traits_2.h>
#include <CGAL/Periodic_2_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <fmt/format.h>

#include <stdexcept>

namespace fdem {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Gt = CGAL::Periodic_2_Delaunay_triangulation_traits_2<K>;
using Vb0 = CGAL::Periodic_2_triangulation_vertex_base_2<Gt>;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Gt, Vb0>;
using Fb = CGAL::Periodic_2_triangulation_face_base_2<Gt>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using P2DT2 = CGAL::Periodic_2_Delaunay_triangulation_2<Gt, Tds>;

Vec2 to_vec(const K::Point_2& p) { return {p.x(), p.y()}; }
}  // namespace

std::vector<VoronoiCell> periodic_voronoi(const std::vector<Vec2>& seeds, double L) {
  if (!(L > 0)) throw std::invalid_argument(fmt::format("periodic_voronoi: box size L = {} must be > 0", L));
  P2DT2 dt(Gt::Iso_rectangle_2(0, 0, L, L));
  std::vector<std::pair<K::Point_2, int>> pts;
  pts.reserve(seeds.size());
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const Vec2& s = seeds[i];
    if (!(s.x() >= 0 && s.x() < L && s.y() >= 0 && s.y() < L))
      throw std::invalid_argument(fmt::format("periodic_voronoi: seed {} = ({}, {}) outside [0,{})²", i, s.x(), s.y(), L));
    pts.emplace_back(K::Point_2(s.x(), s.y()), static_cast<int>(i));
  }
  dt.insert(pts.begin(), pts.end());
  if (dt.number_of_vertices() != seeds.size())
    throw std::invalid_argument(fmt::format("periodic_voronoi: {} of {} seeds are duplicates",
                                            seeds.size() - dt.number_of_vertices(), seeds.size()));
  // Removing the bulk-insertion helper points can leave a valid 1-sheeted triangulation
  // stored as a 9-sheeted one; convert it when it is one.
  if (!dt.is_1_cover() && dt.is_triangulation_in_1_sheet()) dt.convert_to_1_sheeted_covering();
  if (!dt.is_1_cover())
    throw std::invalid_argument(fmt::format(
        "periodic_voronoi: {} seeds are too few or too clustered for a periodic Voronoi tessellation "
        "(the Delaunay triangulation is not a 1-sheeted cover of the torus)", seeds.size()));

  std::vector<VoronoiCell> cells(seeds.size());
  for (auto v = dt.vertices_begin(); v != dt.vertices_end(); ++v) {
    VoronoiCell& cell = cells[v->info()];
    cell.seed = seeds[v->info()];
    // Faces around v in CCW order; each face's circumcentre is a Voronoi vertex. The
    // face's triangle is shifted so that v sits at its own point, which places every
    // neighbour at the image nearest across that face.
    auto f = dt.incident_faces(v), done = f;
    do {
      const auto tri = dt.triangle(f);
      const int iv = f->index(v);
      const Vec2 shift = cell.seed - to_vec(tri[iv]);
      const Vec2 a = to_vec(tri[0]) + shift, b = to_vec(tri[1]) + shift, c = to_vec(tri[2]) + shift;
      cell.polygon.push_back(to_vec(CGAL::circumcenter(K::Point_2(a.x(), a.y()), K::Point_2(b.x(), b.y()),
                                                       K::Point_2(c.x(), c.y()))));
      // The neighbour CCW after v in this face gives one side of the cell.
      const Vec2 q = to_vec(tri[(iv + 1) % 3]) + shift;
      const Vec2 e = q - cell.seed;
      cell.sides.push_back({e.normalized(), 0.5 * e.norm()});
    } while (++f != done);
  }
  return cells;
}

}  // namespace fdem
