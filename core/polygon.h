#pragma once
// Exact properties of a simple polygon (closed implicitly: last vertex joins the first).
#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace fdem {

using Vec2 = Eigen::Vector2d;
using Polygon = std::vector<Vec2>;

struct PolygonProperties {
  double area = 0.0;       // signed area > 0 for counter-clockwise vertices
  Vec2 centroid{0.0, 0.0}; // area centroid
  double polar_moment_centroid = 0.0;  // ∫(x²+y²) dA about the centroid (m^4)
  // Second moments about the centroid (m^4): sxx = ∫x² dA, syy = ∫y² dA, sxy = ∫xy dA
  // (sxx + syy = polar_moment_centroid); needed for a full 3D inertia tensor.
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
};

PolygonProperties polygon_properties(const Polygon& poly);

// Mass and inertia about the centroid of a prism of thickness t (mid-plane z = 0).
struct RigidBodyProperties {
  double mass = 0.0;
  double inertia_zz = 0.0;
  // Full tensor in LIGGGHTS order Ixx Ixy Ixz Iyy Iyz Izz (kg m²). Ixx and Iyy include
  // the thickness term m t²/12 so the tensor is positive definite, as LIGGGHTS requires.
  double inertia_tensor[6] = {0, 0, 0, 0, 0, 0};
};
RigidBodyProperties prism_properties(const PolygonProperties& props, double thickness,
                                     double density);

// True if no two non-adjacent edges cross (a sweep over the edges sorted by x, so a
// packing's contours are checked quickly).
bool polygon_is_simple(const Polygon& poly);

// True if x lies inside the polygon (either orientation), by the crossing number of a
// ray from x towards +x: an edge counts when it straddles the ray's height (one end
// strictly above, the other not) and crosses it right of x. Points exactly on the
// boundary may go either way; exact decisions belong to CGAL (core/overlap_check.h).
bool polygon_contains(const Polygon& poly, const Vec2& x);

// Distance from x to the polygon's boundary (nearest point of any edge; zero-length edges
// count as points) and whether x is inside (crossing number, as polygon_contains).
struct PolygonDistance {
  double distance = 0.0;
  bool inside = false;
  double signed_inside() const { return inside ? distance : -distance; }  // < 0 outside
};
PolygonDistance polygon_distance(const Polygon& poly, const Vec2& x);

// The squared distance from x to the segment from a to b (a point if a = b): the nearest
// point's parameter is clamped to the segment. polygon_distance takes its minimum over
// the edges.
inline double squared_segment_distance(const Vec2& a, const Vec2& b, const Vec2& x) {
  const Vec2 e = b - a;
  const double len2 = e.squaredNorm();
  const double u = len2 > 0 ? std::clamp((x - a).dot(e) / len2, 0.0, 1.0) : 0.0;
  return (a + u * e - x).squaredNorm();
}

}  // namespace fdem
