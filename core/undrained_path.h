#pragma once
// The two marked points of an undrained (constant-volume) stress path (docs/loading_paths.md
// "Undrained"): the phase transformation, where the path turns from contractive (p falls)
// to dilative (p rises), i.e. its first minimum of p; and the instability, the peak of q
// before q drops (static liquefaction of a loose sample), if there is one. LIGGGHTS-free.
#include <optional>
#include <vector>

namespace fdem {

struct PathPoint {
  double eps_a = 0.0;  // axial strain
  double p = 0.0;      // mean stress (Pa, compression positive)
  double q = 0.0;      // deviator (σ_axial − σ_lateral)/2 (Pa)
};

struct PathMarkers {
  std::optional<PathPoint> phase_transformation;
  std::optional<PathPoint> instability;
};

// Finds the markers point by point, so that a run needs no stored path. A minimum of p
// counts once p has risen `tolerance`·p0 above it, a peak of q once q has fallen
// `tolerance`·p0 below it (p0: the first point's p), so that the noise of the stress of a
// granular sample, smaller than that, marks nothing. The first of each is kept.
class PathMarkerFinder {
 public:
  explicit PathMarkerFinder(double tolerance) : tolerance_(tolerance) {}
  void add(const PathPoint& point);
  const PathMarkers& markers() const { return markers_; }

 private:
  double tolerance_;
  bool started_ = false;
  double p0_ = 0.0;
  PathPoint lowest_p_, highest_q_;
  PathMarkers markers_;
};

// The same over a whole path.
PathMarkers find_path_markers(const std::vector<PathPoint>& path, double tolerance);

}  // namespace fdem
