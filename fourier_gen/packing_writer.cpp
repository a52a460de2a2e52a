#include "fourier_gen/packing_writer.h"

#include "core/atomic_file.h"
#include "core/grain_template_library.h"
#include "fourier_gen/csv_io.h"
#include "fourier_gen/packing_preview.h"
#include "fourier_gen/packing_vtp.h"

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace fdem {

namespace fs = std::filesystem;

Circle world_circle(const PackedGrain& g, const Circle& c) {
  return {Eigen::Rotation2Dd(g.theta) * c.c + g.centroid, c.r};
}

namespace {

void write_files(const PackedSample& s, const nlohmann::json& meta, const fs::path& dir) {
  const std::size_t n = s.grains.size();
  std::vector<std::vector<double>> grains, contours, circles;
  std::vector<std::vector<Circle>> world(n);
  std::vector<Polygon> world_contours(n);
  std::vector<double> r0(n);
  std::vector<TemplateEntry> library;
  library.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const PackedGrain& g = s.grains[i];
    if (g.circles.empty()) throw std::invalid_argument(fmt::format("write_packing_folder: grain {} has no ODEC circles", i));
    const double id = static_cast<double>(i);
    grains.push_back({id, g.centroid.x(), g.centroid.y(), g.theta, g.r0, g.area, g.mass, g.inertia});
    for (const Vec2& v : g.world_contour) contours.push_back({id, v.x(), v.y()});
    for (const Circle& c : g.circles) {
      world[i].push_back(world_circle(g, c));
      circles.push_back({id, world[i].back().c.x(), world[i].back().c.y(), c.r});
    }
    world_contours[i] = g.world_contour;
    r0[i] = g.r0;
    library.push_back(make_template_entry(static_cast<int>(i), g.frame_contour, g.r0, g.circles, s.thickness, s.density));
  }
  write_csv((dir / "grains.csv").string(), {"id", "x", "y", "theta", "r0", "area", "mass", "inertia"}, grains);
  write_csv((dir / "contours.csv").string(), {"id", "x", "y"}, contours);
  write_csv((dir / "circles.csv").string(), {"id", "x", "y", "r"}, circles);
  write_template_library((dir / "template_library.txt").string(), library);
  write_contours_vtp((dir / "sample.vtp").string(), world_contours, r0);
  write_circles_vtp((dir / "circles.vtp").string(), world);
  write_packing_preview((dir / "preview.png").string(), world_contours, world, s.L, s.L);

  nlohmann::json j = meta;
  j["format"] = "fdem_packing";
  j["format_version"] = 1;
  j["version"] = FDEM_VERSION;
  j["n_grains"] = n;
  j["Lx"] = s.L;
  j["Ly"] = s.L;
  j["thickness"] = s.thickness;
  j["density"] = s.density;
  j["units"] = "SI (m, kg, rad)";
  j["files"] = {{"grains", "grains.csv"}, {"contours", "contours.csv"}, {"circles", "circles.csv"},
                {"template_library", "template_library.txt"}, {"vtp", "sample.vtp"},
                {"circles_vtp", "circles.vtp"}, {"preview", "preview.png"}};
  write_file_atomically((dir / "packing.json").string(), [&](std::ostream& out) { out << j.dump(2) << "\n"; });
}

}  // namespace

void write_packing_folder(const PackedSample& s, const nlohmann::json& meta, const std::string& dir_str,
                          bool replace) {
  const fs::path dir = fs::absolute(dir_str).lexically_normal();
  const fs::path target = dir.filename().empty() ? dir.parent_path() : dir;
  if (fs::exists(target) && !replace)
    throw std::runtime_error(fmt::format("{}: exists already (pass --force to replace it)", target.string()));
  const fs::path tmp = target.parent_path() / fmt::format(".{}.tmp{}", target.filename().string(), getpid());
  std::error_code ec;
  fs::remove_all(tmp, ec);
  if (!fs::create_directories(tmp, ec) || ec)
    throw std::runtime_error(fmt::format("{}: cannot create folder: {}", tmp.string(), ec.message()));
  try {
    write_files(s, meta, tmp);
    if (fs::exists(target)) {
      const fs::path old = target.parent_path() / fmt::format(".{}.old{}", target.filename().string(), getpid());
      fs::rename(target, old);
      fs::rename(tmp, target);
      fs::remove_all(old);
    } else {
      fs::rename(tmp, target);
    }
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace fdem
