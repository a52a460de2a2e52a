#include "postproc/paraview/paraview_series.h"

#include "postproc/paraview/vtk_error.h"
#include "postproc/paraview/vtp_file.h"

#include "core/atomic_file.h"

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <system_error>

namespace fdem {
namespace fs = std::filesystem;

Polygon placed_contour(const Packing& packing, std::int64_t body_id, const Vec2& centre,
                       double angle) {
  const std::int64_t gid = body_id - 1;
  if (gid < 0 || gid >= static_cast<std::int64_t>(packing.grains.size()))
    throw std::runtime_error(fmt::format("body {} has no grain {} in the packing ({} grains)",
                                         body_id, gid, packing.grains.size()));
  if (packing.contours.size() != packing.grains.size())
    throw std::runtime_error(fmt::format(
        "the packing has no contour of grain {} ({} contours for {} grains: contours.csv "
        "missing or not read)", gid, packing.contours.size(), packing.grains.size()));
  const PackingGrain& g = packing.grains[static_cast<std::size_t>(gid)];
  const double turn = angle - g.theta, c = std::cos(turn), s = std::sin(turn);
  Polygon out;
  out.reserve(packing.contours[static_cast<std::size_t>(gid)].size());
  for (const Vec2& v : packing.contours[static_cast<std::size_t>(gid)]) {
    const Vec2 d = v - Vec2(g.x, g.y);
    out.emplace_back(centre.x() + c * d.x() - s * d.y(), centre.y() + s * d.x() + c * d.y());
  }
  return out;
}

double normal_force(const Contact& c) { return c.force.dot(c.normal); }

double tangential_force(const Contact& c) {
  return c.force.x() * -c.normal.y() + c.force.y() * c.normal.x();
}

namespace {

vtkSmartPointer<vtkDoubleArray> doubles(const char* name, int components, vtkIdType tuples) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

vtkSmartPointer<vtkTypeInt64Array> int64s(const char* name, vtkIdType tuples) {
  auto a = vtkSmartPointer<vtkTypeInt64Array>::New();
  a->SetName(name);
  a->SetNumberOfTuples(tuples);
  return a;
}

// TimeValue is the name ParaView reads as the time of a single file.
void add_field_data(vtkPolyData* pd, const SeriesFrame& f) {
  vtkFieldData* fd = pd->GetFieldData();
  auto time = doubles("TimeValue", 1, 1);
  time->SetValue(0, f.time);
  auto step = int64s("step", 1);
  step->SetValue(0, f.step);
  auto origin = doubles("cell_origin", 2, 1);
  origin->SetTuple2(0, f.cell_origin.x(), f.cell_origin.y());
  auto size = doubles("cell_size", 2, 1);
  size->SetTuple2(0, f.cell_size.x(), f.cell_size.y());
  auto thickness = doubles("thickness", 1, 1);
  thickness->SetValue(0, f.thickness);
  for (vtkAbstractArray* a : {static_cast<vtkAbstractArray*>(time), static_cast<vtkAbstractArray*>(step),
                              static_cast<vtkAbstractArray*>(origin), static_cast<vtkAbstractArray*>(size),
                              static_cast<vtkAbstractArray*>(thickness)})
    fd->AddArray(a);
}

}  // namespace

vtkSmartPointer<vtkPolyData> grain_polydata(const Packing& packing, const SeriesFrame& frame) {
  const auto n = static_cast<vtkIdType>(frame.grains.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  auto grain_id = int64s("grain_id", n);
  auto rotation = doubles("rotation", 1, n);
  auto velocity = doubles("velocity", 3, n);
  auto omega = doubles("angular_velocity", 1, n);
  for (vtkIdType i = 0; i < n; ++i) {
    const GrainPose& g = frame.grains[static_cast<std::size_t>(i)];
    const Polygon contour = placed_contour(packing, g.id, g.centre, g.angle);
    polys->InsertNextCell(static_cast<vtkIdType>(contour.size()));
    for (const Vec2& v : contour) polys->InsertCellPoint(points->InsertNextPoint(v.x(), v.y(), 0.0));
    grain_id->SetValue(i, g.id - 1);
    rotation->SetValue(i, g.rotation);
    velocity->SetTuple3(i, g.velocity.x(), g.velocity.y(), 0.0);
    omega->SetValue(i, g.omega);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  vtkCellData* cd = pd->GetCellData();
  cd->AddArray(grain_id);
  cd->AddArray(rotation);
  if (frame.has_velocities) {
    cd->AddArray(velocity);
    cd->AddArray(omega);
  }
  cd->SetActiveScalars("rotation");
  add_field_data(pd, frame);
  return pd;
}

vtkSmartPointer<vtkPolyData> contact_polydata(const SeriesFrame& frame) {
  std::map<std::int64_t, Vec2> centre;
  for (const GrainPose& g : frame.grains) centre[g.id] = g.centre;
  const auto n = static_cast<vtkIdType>(frame.contacts.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(3 * n);
  vtkNew<vtkCellArray> lines;
  auto force = doubles("force", 3, n);
  auto f_n = doubles("f_n", 1, n);
  auto abs_f_n = doubles("abs_f_n", 1, n);
  auto f_t = doubles("f_t", 1, n);
  auto normal = doubles("normal", 3, n);
  auto grain_p = int64s("grain_p", n);
  auto grain_q = int64s("grain_q", n);
  auto point_abs_f_n = doubles("abs_f_n", 1, 3 * n);
  for (vtkIdType k = 0; k < n; ++k) {
    const Contact& c = frame.contacts[static_cast<std::size_t>(k)];
    const auto p = centre.find(c.body_p);
    if (p == centre.end() || !centre.count(c.body_q))
      throw std::runtime_error(fmt::format("step {}: contact of bodies {} and {}: body {} is not a "
                                           "grain of the frame", frame.step, c.body_p, c.body_q,
                                           p == centre.end() ? c.body_p : c.body_q));
    const Vec2 a = p->second, m = a + c.contact_point, b = a + c.branch;
    points->SetPoint(3 * k, a.x(), a.y(), 0.0);
    points->SetPoint(3 * k + 1, m.x(), m.y(), 0.0);
    points->SetPoint(3 * k + 2, b.x(), b.y(), 0.0);
    const vtkIdType ids[3] = {3 * k, 3 * k + 1, 3 * k + 2};
    lines->InsertNextCell(3, ids);
    const double fn = normal_force(c);
    force->SetTuple3(k, c.force.x(), c.force.y(), 0.0);
    f_n->SetValue(k, fn);
    abs_f_n->SetValue(k, std::fabs(fn));
    f_t->SetValue(k, tangential_force(c));
    normal->SetTuple3(k, c.normal.x(), c.normal.y(), 0.0);
    grain_p->SetValue(k, c.body_p - 1);
    grain_q->SetValue(k, c.body_q - 1);
    for (int j = 0; j < 3; ++j) point_abs_f_n->SetValue(3 * k + j, std::fabs(fn));
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetLines(lines);
  vtkCellData* cd = pd->GetCellData();
  for (vtkAbstractArray* a : {static_cast<vtkAbstractArray*>(force), static_cast<vtkAbstractArray*>(f_n),
                              static_cast<vtkAbstractArray*>(abs_f_n), static_cast<vtkAbstractArray*>(f_t),
                              static_cast<vtkAbstractArray*>(normal), static_cast<vtkAbstractArray*>(grain_p),
                              static_cast<vtkAbstractArray*>(grain_q)})
    cd->AddArray(a);
  cd->SetActiveScalars("abs_f_n");
  pd->GetPointData()->AddArray(point_abs_f_n);
  pd->GetPointData()->SetActiveScalars("abs_f_n");
  add_field_data(pd, frame);
  return pd;
}

std::string pvd_collection(const std::vector<std::pair<double, std::string>>& entries) {
  std::string s =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, file] : entries)
    s += fmt::format("  <DataSet timestep=\"{:.17g}\" part=\"0\" file=\"{}\"/>\n", t, file);
  return s + "</Collection>\n</VTKFile>\n";
}

std::vector<std::pair<double, std::string>> read_pvd_collection(const std::string& path) {
  const auto bad = [&](const std::string& why) {
    return std::runtime_error(fmt::format("{}: not a ParaView collection: {}", path, why));
  };
  if (!fs::is_regular_file(path)) throw bad("no such file");
  vtkNew<vtkXMLDataParser> parser;
  vtkNew<KeepVtkError> error;
  parser->AddObserver(vtkCommand::ErrorEvent, error);
  parser->SetFileName(path.c_str());
  if (parser->Parse() != 1)
    throw bad(error->message.empty() ? "the XML does not parse" : error->message);
  vtkXMLDataElement* root = parser->GetRootElement();
  if (!root || std::strcmp(root->GetName(), "VTKFile") != 0 || !root->GetAttribute("type") ||
      std::strcmp(root->GetAttribute("type"), "Collection") != 0)
    throw bad("the root element is not <VTKFile type=\"Collection\">");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  if (!collection) throw bad("no <Collection> element");
  std::vector<std::pair<double, std::string>> entries;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = collection->GetNestedElement(i);
    if (std::strcmp(e->GetName(), "DataSet") != 0) continue;
    double t = 0.0;
    const char* file = e->GetAttribute("file");
    if (!e->GetScalarAttribute("timestep", t) || !file)
      throw bad(fmt::format("DataSet {} has no timestep or no file", entries.size() + 1));
    entries.emplace_back(t, file);
  }
  return entries;
}

ParaviewSeries::ParaviewSeries(std::string dir, bool with_contacts)
    : dir_(std::move(dir)), with_contacts_(with_contacts) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_))
    throw std::runtime_error(fmt::format("cannot create directory '{}': {}", dir_,
                                         ec ? ec.message() : "not a directory"));
}

namespace {
// Adds (time, file) or replaces the entry of the same file.
void list_entry(std::vector<std::pair<double, std::string>>& entries, double time,
                const std::string& file) {
  const auto same = std::find_if(entries.begin(), entries.end(),
                                 [&](const auto& e) { return e.second == file; });
  if (same != entries.end()) same->first = time;
  else entries.emplace_back(time, file);
}
}  // namespace

void ParaviewSeries::write(const Packing& packing, const SeriesFrame& frame) {
  const fs::path dir(dir_);
  const std::string grains = fmt::format("grains.{}.vtp", frame.step);
  write_polydata((dir / grains).string(), grain_polydata(packing, frame), VtpEncoding::Binary);
  std::string contacts;
  if (with_contacts_) {
    contacts = fmt::format("contacts.{}.vtp", frame.step);
    write_polydata((dir / contacts).string(), contact_polydata(frame), VtpEncoding::Binary);
  }
  list_entry(grains_, frame.time, grains);
  write_file_atomically((dir / "grains.pvd").string(),
                        [&](std::ostream& o) { o << pvd_collection(grains_); });
  if (!with_contacts_) return;
  list_entry(contacts_, frame.time, contacts);
  write_file_atomically((dir / "contacts.pvd").string(),
                        [&](std::ostream& o) { o << pvd_collection(contacts_); });
}

}  // namespace fdem
