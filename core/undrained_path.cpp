#include "core/undrained_path.h"

namespace fdem {

void PathMarkerFinder::add(const PathPoint& point) {
  if (!started_) {
    started_ = true;
    p0_ = point.p;
    lowest_p_ = highest_q_ = point;
    return;
  }
  const double margin = tolerance_ * p0_;
  if (!markers_.phase_transformation) {
    if (point.p < lowest_p_.p) lowest_p_ = point;
    // A path that rises from its first point has no contractive part to turn from.
    else if (point.p > lowest_p_.p + margin && lowest_p_.p < p0_)
      markers_.phase_transformation = lowest_p_;
  }
  if (!markers_.instability) {
    if (point.q > highest_q_.q) highest_q_ = point;
    else if (point.q < highest_q_.q - margin) markers_.instability = highest_q_;
  }
}

PathMarkers find_path_markers(const std::vector<PathPoint>& path, double tolerance) {
  PathMarkerFinder finder(tolerance);
  for (const PathPoint& point : path) finder.add(point);
  return finder.markers();
}

}  // namespace fdem
