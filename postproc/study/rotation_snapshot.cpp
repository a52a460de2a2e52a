#include "postproc/study/rotation_snapshot.h"

#include "core/atomic_file.h"
#include "postproc/study/gnuplot_run.h"

#include <fmt/format.h>

#include <algorithm>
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
    PlacedGrain p;
    p.rotation = r.rotation;
    try {
      p.contour = placed_contour(packing, r.id, Vec2(r.x, r.y), r.angle);
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("grain dump step {}: {}", dump.cell.step, e.what()));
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

SeriesFrame dump_frame(const GrainDump& grains, const ContactDump* contacts) {
  SeriesFrame f;
  f.step = grains.cell.step;
  f.time = static_cast<double>(grains.cell.step);
  f.cell_size = {grains.cell.lx, grains.cell.ly};
  f.thickness = grains.cell.thickness;
  f.has_velocities = false;
  for (const GrainRecord& r : grains.grains) f.grains.push_back({r.id, {r.x, r.y}, r.angle, r.rotation});
  if (contacts) f.contacts = contacts->contacts;
  return f;
}

std::size_t write_paraview_series(const std::string& case_dir) {
  const auto dumps = find_grain_dumps(case_dir);
  if (dumps.empty()) return 0;
  const auto contact_dump = [](const std::string& grain_dump) {
    const fs::path p(grain_dump);
    const std::string name = p.filename().string();  // grains.<step>.csv
    return (p.parent_path() / ("contacts" + name.substr(std::string("grains").size()))).string();
  };
  const bool with_contacts = std::all_of(dumps.begin(), dumps.end(), [&](const auto& d) {
    return fs::exists(contact_dump(d.second));
  });
  const Packing packing = read_packing((fs::path(case_dir) / "packing").string());
  ParaviewSeries series((fs::path(case_dir) / "paraview").string(), with_contacts);
  for (const auto& [step, path] : dumps) {
    const GrainDump grains = read_grain_dump(path);
    ContactDump contacts;
    if (with_contacts) contacts = read_contact_dump(contact_dump(path));
    try {
      series.write(packing, dump_frame(grains, with_contacts ? &contacts : nullptr));
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("{}: {}", path, e.what()));
    }
  }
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
