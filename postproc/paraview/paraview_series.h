#pragma once
// A sheared sample for ParaView: the grains and the contact force network of a step as
// VTK PolyData, written with VTK's own XML writer (vtp_file.h), and the .pvd collections
// that make a time series of them (docs/formats.md, "ParaView series").
//
//   grains.<step>.vtp    one polygon per grain: its packing contour placed at the body's
//                        pose (placed_contour); cell data grain_id, rotation, and
//                        velocity, angular_velocity when the frame has them
//   contacts.<step>.vtp  one polyline per contact: centre of p → contact point → centre
//                        of q's image nearest p (centre of p + branch vector, so a line
//                        across the periodic boundary leaves the cell); cell data force,
//                        f_n, abs_f_n, f_t, normal, grain_p, grain_q; point data abs_f_n
//                        (every line has its own three points: a Tube filter scales by it)
//   grains.pvd, contacts.pvd   the collections, one entry per step with its time value
// Field data of every .vtp: TimeValue (the frame's time), step, cell_origin, cell_size,
// thickness.
//
// LIGGGHTS-free: fix fdem/vtk (liggghts_plugin/fix_fdem_vtk.cpp) fills a SeriesFrame
// from the run, the study (postproc/study/rotation_snapshot.cpp) from fix fdem/dump's
// dumps.
#include "core/contact.h"
#include "core/packing_reader.h"
#include "core/polygon.h"

#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

class vtkPolyData;

namespace fdem {

// The pose convention of fdem/insert (liggghts_plugin/fdem_insert.cpp): body id+1 starts
// with grain id's packing orientation θ0 about its centroid c0, so its contour now is
// R(angle − θ0)·(p − c0) + centre for every vertex p of the packing's contour. Throws
// std::runtime_error naming the body if the packing has no grain body_id − 1 or no
// contours (contours.csv not read).
Polygon placed_contour(const Packing& packing, std::int64_t body_id, const Vec2& centre,
                       double angle);

// One grain of a frame.
struct GrainPose {
  std::int64_t id = -1;     // body id = packing grain id + 1
  Vec2 centre{0.0, 0.0};    // centroid (m)
  double angle = 0.0;       // orientation about z (rad)
  double rotation = 0.0;    // accumulated rotation since the start of shear (rad)
  Vec2 velocity{0.0, 0.0};  // of the centroid (m/s)
  double omega = 0.0;       // angular velocity about z (rad/s)
};

// The state of one output step.
struct SeriesFrame {
  std::int64_t step = 0;
  double time = 0.0;  // the series' time value (fix fdem/vtk: the axial strain ε_a)
  Vec2 cell_origin{0.0, 0.0}, cell_size{0.0, 0.0};  // periodic cell (m)
  double thickness = 0.0;                           // sample thickness t (m)
  bool has_velocities = true;  // false: no velocity arrays (the grain dumps have none)
  std::vector<GrainPose> grains;
  // body_p, body_q are GrainPose ids; contact_point is relative to the centre of p.
  ContactList contacts;
};

// Throws std::runtime_error as placed_contour does.
vtkSmartPointer<vtkPolyData> grain_polydata(const Packing& packing, const SeriesFrame& frame);
// Throws std::runtime_error naming the contact's bodies if body p is not in frame.grains.
vtkSmartPointer<vtkPolyData> contact_polydata(const SeriesFrame& frame);

// Per contact: the normal force f·n (compression positive: n points from p to q and f is
// the force on q), the signed tangential force f·t with t = n turned +90° about z.
double normal_force(const Contact& c);
double tangential_force(const Contact& c);

// ParaView collection: (time value, file relative to the .pvd) per entry, the time with
// 17 significant digits (it reads back as the same double).
std::string pvd_collection(const std::vector<std::pair<double, std::string>>& entries);

// The (time value, file) entries of a ParaView collection, in file order, read with
// VTK's XML parser. Throws std::runtime_error naming the path if it is not a VTKFile of
// type Collection whose DataSet elements each have a numeric timestep and a file.
std::vector<std::pair<double, std::string>> read_pvd_collection(const std::string& path);

// A series in one folder: write() adds a frame's DIR/grains.<step>.vtp (and
// DIR/contacts.<step>.vtp) and rewrites DIR/grains.pvd (and DIR/contacts.pvd) to list
// every frame written so far, each file atomically, so that an interrupted run leaves a
// series ParaView opens. A frame of a step already written replaces it in the lists.
class ParaviewSeries {
 public:
  // Creates DIR (and its parents). Throws std::runtime_error naming it if it cannot.
  explicit ParaviewSeries(std::string dir, bool with_contacts = true);
  // Throws std::runtime_error (a file that cannot be written, an unknown body).
  void write(const Packing& packing, const SeriesFrame& frame);
  std::size_t size() const { return grains_.size(); }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  bool with_contacts_ = true;
  std::vector<std::pair<double, std::string>> grains_, contacts_;
};

}  // namespace fdem
