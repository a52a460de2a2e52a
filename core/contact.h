#pragma once
// One sphere–sphere contact between two rigid bodies, in the 2D (x, y) plane.
// This is the record that the plugin's contact gatherer produces and the offline
// reducer parses; all micromechanics functions in core/ take a span of these.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace fdem {

struct Contact {
  std::int64_t body_p = -1;   // body ids (grain ids of the packing, 0-based or as dumped)
  std::int64_t body_q = -1;
  std::int64_t sphere_p = -1; // atom tags of the two spheres in contact: with the body ids
  std::int64_t sphere_q = -1; // they give a canonical order independent of MPI ranks
  Eigen::Vector2d normal{0, 0};   // unit normal from body p towards body q
  Eigen::Vector2d force{0, 0};    // total contact force on q exerted by p
  Eigen::Vector2d branch{0, 0};   // centroid(q) − centroid(p), minimum image
  Eigen::Vector2d contact_point{0, 0};  // relative to the centroid of body p (r^c of p)
};

using ContactList = std::vector<Contact>;

}  // namespace fdem
