#include "postproc/study/rotation_snapshot.h"

#include "core/atomic_file.h"
#include "postproc/study/gnuplot_run.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <stdexcept>

namespace fdem::study {
namespace fs = std::filesystem;

std::vector<PlacedGrain> place_grains(const Packing& packing, const GrainDump& dump) {
  std::vector<PlacedGrain> out;
  out.reserve(dump.grains.size());
  for (const GrainRecord& r : dump.grains) {
    const std::int64_t gid = r.id - 1;
    if (gid < 0 || gid >= static_cast<std::int64_t>(packing.contours.size()))
      throw std::runtime_error(fmt::format(
          "grain dump step {}: body {} has no grain {} in the packing ({} contours)",
          dump.cell.step, r.id, gid, packing.contours.size()));
    const PackingGrain& g = packing.grains[static_cast<std::size_t>(gid)];
    const double turn = r.angle - g.theta, c = std::cos(turn), s = std::sin(turn);
    PlacedGrain p;
    p.rotation = r.rotation;
    for (const Vec2& v : packing.contours[static_cast<std::size_t>(gid)]) {
      const Vec2 d = v - Vec2(g.x, g.y);
      p.contour.emplace_back(r.x + c * d.x() - s * d.y(), r.y + s * d.x() + c * d.y());
    }
    out.push_back(std::move(p));
  }
  return out;
}

std::string gnuplot_polygons(const std::vector<PlacedGrain>& grains) {
  std::string s;
  for (const auto& g : grains) {
    for (const Vec2& v : g.contour) s += fmt::format("{:.6g} {:.6g} {:.6g}\n", v.x(), v.y(), g.rotation);
    if (!g.contour.empty())
      s += fmt::format("{:.6g} {:.6g} {:.6g}\n", g.contour[0].x(), g.contour[0].y(), g.rotation);
    s += "\n";
  }
  return s;
}

std::string vtp_polygons(const std::vector<PlacedGrain>& grains) {
  std::size_t n_points = 0;
  for (const auto& g : grains) n_points += g.contour.size();
  std::string pts, conn, offs, rot, ids;
  std::size_t k = 0;
  for (std::size_t i = 0; i < grains.size(); ++i) {
    for (const Vec2& v : grains[i].contour) {
      pts += fmt::format("{:.9g} {:.9g} 0\n", v.x(), v.y());
      conn += fmt::format("{} ", k++);
    }
    offs += fmt::format("{} ", k);
    rot += fmt::format("{:.9g} ", grains[i].rotation);
    ids += fmt::format("{} ", i);
  }
  return fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "<PolyData><Piece NumberOfPoints=\"{}\" NumberOfPolys=\"{}\">\n"
      "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n{}"
      "</DataArray></Points>\n"
      "<Polys><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n{}\n"
      "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n{}\n"
      "</DataArray></Polys>\n"
      "<CellData Scalars=\"rotation\"><DataArray type=\"Float64\" Name=\"rotation\" "
      "format=\"ascii\">\n{}\n</DataArray><DataArray type=\"Int64\" Name=\"grain_id\" "
      "format=\"ascii\">\n{}\n</DataArray></CellData>\n"
      "</Piece></PolyData></VTKFile>\n",
      n_points, grains.size(), pts, conn, offs, rot, ids);
}

std::string pvd_collection(const std::vector<std::pair<double, std::string>>& entries) {
  std::string s =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, file] : entries)
    s += fmt::format("  <DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}\"/>\n", t, file);
  return s + "</Collection>\n</VTKFile>\n";
}

std::vector<std::pair<long long, std::string>> find_grain_dumps(const std::string& case_dir) {
  static const std::regex name(R"(grains\.(\d+)\.csv)");
  std::vector<fs::path> dirs;
  if (fs::is_directory(fs::path(case_dir) / "run" / "dumps"))
    dirs.push_back(fs::path(case_dir) / "run" / "dumps");
  std::map<int, fs::path> resumes;  // resume<k>, in attempt order
  if (fs::is_directory(case_dir))
    for (const auto& e : fs::directory_iterator(case_dir)) {
      const std::string n = e.path().filename().string();
      if (e.is_directory() && n.rfind("resume", 0) == 0 && fs::is_directory(e.path() / "dumps"))
        resumes[std::atoi(n.c_str() + 6)] = e.path() / "dumps";
    }
  for (const auto& [k, d] : resumes) dirs.push_back(d);
  std::map<long long, std::string> by_step;
  for (const auto& d : dirs)
    for (const auto& e : fs::directory_iterator(d)) {
      std::smatch m;
      const std::string n = e.path().filename().string();
      if (std::regex_match(n, m, name)) by_step[std::stoll(m[1])] = e.path().string();
    }
  return {by_step.begin(), by_step.end()};
}

std::size_t write_paraview_series(const std::string& case_dir) {
  const auto dumps = find_grain_dumps(case_dir);
  if (dumps.empty()) return 0;
  const Packing packing = read_packing((fs::path(case_dir) / "packing").string());
  const fs::path out = fs::path(case_dir) / "paraview";
  fs::create_directories(out);
  std::vector<std::pair<double, std::string>> entries;
  for (const auto& [step, path] : dumps) {
    const std::string name = fmt::format("grains.{}.vtp", step);
    const auto grains = place_grains(packing, read_grain_dump(path));
    write_file_atomically((out / name).string(), [&](std::ostream& o) { o << vtp_polygons(grains); });
    entries.emplace_back(static_cast<double>(step), name);
  }
  write_file_atomically((out / "grains.pvd").string(),
                        [&](std::ostream& o) { o << pvd_collection(entries); });
  return dumps.size();
}

std::string snapshot_title(const std::string& label, long long step, const CsvColumns* shear) {
  if (shear && shear->has("step") && shear->has("eps_a")) {
    const auto& steps = shear->col("step");
    const auto& eps = shear->col("eps_a");
    for (std::size_t k = 0; k < steps.size() && k < eps.size(); ++k)
      if (steps[k] == static_cast<double>(step) && std::isfinite(eps[k]))
        return fmt::format("{}, {{/Symbol e}}_a = {:.3f} (step {})", label, eps[k], step);
  }
  return fmt::format("{}, step {}", label, step);
}

bool render_rotation_snapshot(const std::string& case_dir, const std::string& label,
                              const std::string& scripts_dir, const std::string& png) {
  const auto dumps = find_grain_dumps(case_dir);
  if (dumps.empty()) return false;
  const Packing packing = read_packing((fs::path(case_dir) / "packing").string());
  const GrainDump dump = read_grain_dump(dumps.back().second);
  const std::string data = (fs::path(case_dir) / "paraview" / "snapshot_polygons.txt").string();
  fs::create_directories(fs::path(data).parent_path());
  write_file_atomically(data, [&](std::ostream& o) { o << gnuplot_polygons(place_grains(packing, dump)); });
  CsvColumns shear;
  const fs::path shear_path = fs::path(case_dir) / "run" / "shear.csv";
  const bool have_shear = fs::exists(shear_path);
  if (have_shear) shear = read_csv_columns(shear_path.string());
  run_gnuplot((fs::path(scripts_dir) / "snapshot_rotation.gp").string(),
              fmt::format("data='{}'; lx={:.9g}; ly={:.9g}; label='{}'", data, dump.cell.lx,
                          dump.cell.ly, snapshot_title(label, dump.cell.step, have_shear ? &shear : nullptr)),
              png);
  return true;
}

}  // namespace fdem::study
