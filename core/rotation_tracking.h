#pragma once
// Accumulated (unwrapped) in-plane rotation of every body since the start of shear, and
// the rotation mobility θ = sqrt(Σ_i Δθ_i² / N_p) (docs/method.md §13).
// Orientations come in wrapped, e.g. from a quaternion, so the change between two
// evaluations is unwrapped to (−π, π]: evaluations must be frequent enough that no body
// turns by π or more between them. Bodies are matched by id, not by position in the
// input, so rank migration and periodic wrapping of the centroid do not matter.
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace fdem {

// Wraps an angle to (−π, π].
double wrap_angle(double angle);

// In-plane angle of a rotation about z given as a unit quaternion (w, x, y, z) with
// x = y = 0: 2 atan2(z, w), wrapped.
double planar_angle_from_quaternion(double w, double z);

class RotationTracker {
 public:
  // Forgets everything; the next update() of a body defines its Δθ = 0.
  void reset();
  // ids[k] has the wrapped orientation angles[k]. A body seen for the first time starts
  // at Δθ = 0; a known body adds wrap_angle(angle − previous angle).
  void update(const std::vector<std::int64_t>& ids, const std::vector<double>& angles);
  // Δθ of a body (0 for an unknown id).
  double accumulated(std::int64_t id) const;
  // Δθ the body would have if update() saw it at the wrapped orientation `angle` now,
  // without updating: for a reader that must not add a sample (each sample adds its own
  // round-off to the sum). The same value as accumulated() right after update() at that
  // angle; 0 for an unknown id.
  double accumulated_at(std::int64_t id, double angle) const;
  // Δθ of every known body, in ascending id order.
  const std::map<std::int64_t, double>& accumulated_by_id() const { return accumulated_; }
  // The wrapped orientation of every known body at the last update(), in ascending id
  // order; with accumulated_by_id() the whole state (restart files).
  const std::map<std::int64_t, double>& last_angle_by_id() const { return last_angle_; }
  void restore(std::map<std::int64_t, double> last_angle,
               std::map<std::int64_t, double> accumulated) {
    last_angle_ = std::move(last_angle);
    accumulated_ = std::move(accumulated);
  }

 private:
  std::map<std::int64_t, double> last_angle_;
  std::map<std::int64_t, double> accumulated_;
};

// sqrt(mean of Δθ_i²); 0 for no bodies.
double rotation_mobility(const std::vector<double>& accumulated_rotations);

}  // namespace fdem
