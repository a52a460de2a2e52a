#include "fourier_gen/packing_writer.h"

#include "core/atomic_file.h"
#include "core/grain_template_library.h"
#include "fourier_gen/csv_io.h"
#include "fourier_gen/interrupt.h"
#include "fourier_gen/packing_preview.h"
#include "fourier_gen/packing_vtp.h"

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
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
    for (double v : shape_index_values(g.indices)) grains.back().push_back(v);
    for (const Vec2& v : g.world_contour) contours.push_back({id, v.x(), v.y()});
    for (const Circle& c : g.circles) {
      world[i].push_back(world_circle(g, c));
      circles.push_back({id, world[i].back().c.x(), world[i].back().c.y(), c.r});
    }
    world_contours[i] = g.world_contour;
    r0[i] = g.r0;
    library.push_back(make_template_entry(static_cast<int>(i), g.frame_contour, g.r0, g.circles, s.thickness, s.density));
  }
  throw_if_interrupted();
  std::vector<std::string> grain_columns{"id", "x", "y", "theta", "r0", "area", "mass", "inertia"};
  grain_columns.insert(grain_columns.end(), shape_index_names().begin(), shape_index_names().end());
  write_csv((dir / "grains.csv").string(), grain_columns, grains);
  throw_if_interrupted();
  write_csv((dir / "contours.csv").string(), {"id", "x", "y"}, contours);
  throw_if_interrupted();
  write_csv((dir / "circles.csv").string(), {"id", "x", "y", "r"}, circles);
  throw_if_interrupted();
  write_template_library((dir / "template_library.txt").string(), library);
  throw_if_interrupted();
  write_contours_vtp((dir / "sample.vtp").string(), world_contours, r0);
  throw_if_interrupted();
  write_circles_vtp((dir / "circles.vtp").string(), world);
  throw_if_interrupted();
  write_packing_preview((dir / "preview.png").string(), world_contours, world, s.L, s.L);
  throw_if_interrupted();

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

// The folder itself for "DIR/" or "DIR/.": absolute, normalised, no trailing slash.
fs::path target_of(const std::string& dir) {
  const fs::path p = fs::absolute(dir).lexically_normal();
  return p.filename().empty() ? p.parent_path() : p;
}

const char* kind_of(const struct stat& st) {
  if (S_ISDIR(st.st_mode)) return "folder";
  if (S_ISREG(st.st_mode)) return "regular file";
  if (S_ISLNK(st.st_mode)) return "symbolic link";
  if (S_ISFIFO(st.st_mode)) return "FIFO (named pipe)";
  if (S_ISCHR(st.st_mode)) return "character device";
  if (S_ISBLK(st.st_mode)) return "block device";
  if (S_ISSOCK(st.st_mode)) return "socket";
  return "special file";
}

bool all_digits(const std::string& s) {
  return !s.empty() && s.size() <= 18 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// A packing file, or the temporary file of one that the atomic writers were writing.
bool packing_or_temporary_name(const std::string& name) {
  for (const std::string& f : packing_file_names()) {
    if (name == f) return true;
    if (name.rfind(f + ".tmp", 0) != 0) continue;
    std::string rest = name.substr(f.size() + 4);
    for (const char* ext : {".vtp", ".png"})
      if (rest.size() > 4 && rest.compare(rest.size() - 4, 4, ext) == 0) rest.resize(rest.size() - 4);
    if (all_digits(rest)) return true;
  }
  return false;
}

bool process_alive(long long pid) {
  if (pid <= 0 || pid > std::numeric_limits<pid_t>::max()) return false;
  return kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

const std::vector<std::string>& packing_file_names() {
  static const std::vector<std::string> names{"packing.json", "grains.csv",  "contours.csv", "circles.csv",
                                              "template_library.txt", "sample.vtp", "circles.vtp", "preview.png"};
  return names;
}

std::string why_not_a_packing_folder(const std::string& dir) {
  struct stat st {};
  if (lstat(dir.c_str(), &st) != 0) return "does not exist";
  if (!S_ISDIR(st.st_mode)) return fmt::format("is a {}, not a folder", kind_of(st));
  const fs::path json = fs::path(dir) / "packing.json";
  std::ifstream in(json);
  if (!in) return "holds no packing.json, so it is not a packing folder";
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception&) {
    return fmt::format("{} is not valid JSON, so it is not a packing folder", json.string());
  }
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string() || j["format"] != "fdem_packing")
    return fmt::format("{} has no \"format\": \"fdem_packing\", so it is not a packing folder", json.string());
  std::set<std::string> allowed(packing_file_names().begin(), packing_file_names().end());
  if (j.contains("files") && j["files"].is_object())
    for (const auto& f : j["files"].items())
      if (f.value().is_string()) allowed.insert(f.value().get<std::string>());
  std::vector<std::string> foreign;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!allowed.count(name) || !e.is_regular_file()) foreign.push_back(name);
  }
  if (foreign.empty()) return "";
  std::sort(foreign.begin(), foreign.end());
  const std::size_t shown = std::min<std::size_t>(foreign.size(), 5);
  return fmt::format("holds {} that fourier_gen pack did not write ({}{})",
                     foreign.size() == 1 ? "an entry" : fmt::format("{} entries", foreign.size()),
                     fmt::join(foreign.begin(), foreign.begin() + shown, ", "), foreign.size() > shown ? ", ..." : "");
}

void check_packing_target(const std::string& dir, bool replace) {
  if (dir.empty()) throw std::runtime_error("pack: empty output folder name");
  const fs::path target = target_of(dir);
  const fs::path parent = target.parent_path();
  struct stat st {};
  if (stat(parent.c_str(), &st) != 0)
    throw std::runtime_error(fmt::format("{}: folder does not exist (it would hold the packing folder {}); create it first",
                                         parent.string(), dir));
  if (!S_ISDIR(st.st_mode))
    throw std::runtime_error(fmt::format("{}: is a {}, not a folder (it would hold the packing folder {})", parent.string(),
                                         kind_of(st), dir));
  if (lstat(target.c_str(), &st) != 0) return;  // a new folder
  if (S_ISLNK(st.st_mode))
    throw std::runtime_error(fmt::format("{}: is a symbolic link; refusing to replace it (give the folder itself)", dir));
  if (!S_ISDIR(st.st_mode))
    throw std::runtime_error(
        fmt::format("{}: exists and is a {}, not a packing folder; refusing to replace it", dir, kind_of(st)));
  if (!replace) throw std::runtime_error(fmt::format("{}: exists already (pass --force to replace a packing folder)", dir));
  const std::string why = why_not_a_packing_folder(target.string());
  if (!why.empty())
    throw std::runtime_error(fmt::format(
        "{}: {}; --force replaces only a packing folder written by fourier_gen pack, so it is left untouched", dir, why));
}

std::vector<std::string> remove_stale_packing_temporaries(const std::string& dir) {
  const fs::path target = target_of(dir);
  const std::string prefix = "." + target.filename().string() + ".";
  std::vector<std::string> said;
  std::error_code ec;
  std::vector<fs::path> found;
  for (fs::directory_iterator it(target.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    if (rest.size() > 3 && (rest.compare(0, 3, "tmp") == 0 || rest.compare(0, 3, "old") == 0) && all_digits(rest.substr(3)))
      found.push_back(it->path());
  }
  std::sort(found.begin(), found.end());
  for (const fs::path& p : found) {
    const std::string name = p.filename().string();
    const bool old = name.compare(prefix.size(), 3, "old") == 0;
    const long long pid = std::stoll(name.substr(prefix.size() + 3));
    if (pid == static_cast<long long>(getpid())) continue;  // this process's own name, removed when reused
    if (process_alive(pid)) {
      said.push_back(fmt::format("{}: left alone: process {} that writes it is still running", p.string(), pid));
      continue;
    }
    struct stat st {};
    if (lstat(p.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
      said.push_back(fmt::format("{}: left alone: a {}, not a temporary packing folder", p.string(), kind_of(st)));
      continue;
    }
    std::string foreign;
    for (const auto& e : fs::directory_iterator(p, ec))
      if (!e.is_regular_file() || !packing_or_temporary_name(e.path().filename().string())) {
        foreign = e.path().filename().string();
        break;
      }
    if (!foreign.empty()) {
      said.push_back(fmt::format("{}: left alone: it holds {}, which fourier_gen pack does not write", p.string(), foreign));
      continue;
    }
    if (old && !fs::exists(target)) {
      said.push_back(fmt::format("{}: left alone: it is the packing folder that {} was replacing when process {} was "
                                 "killed; rename it back to {} if you want it",
                                 p.string(), dir, pid, target.string()));
      continue;
    }
    fs::remove_all(p, ec);
    if (ec)
      said.push_back(fmt::format("{}: cannot remove the stale temporary folder: {}", p.string(), ec.message()));
    else
      said.push_back(fmt::format("{}: removed the stale temporary folder left by pack process {} (no longer running)",
                                 p.string(), pid));
  }
  return said;
}

void write_packing_folder(const PackedSample& s, const nlohmann::json& meta, const std::string& dir, bool replace) {
  write_folder_atomically(dir, replace, [&](const fs::path& tmp) { write_files(s, meta, tmp); });
}

void write_folder_atomically(const std::string& dir_str, bool replace,
                             const std::function<void(const fs::path& tmp)>& write) {
  check_packing_target(dir_str, replace);
  const fs::path target = target_of(dir_str);
  const fs::path tmp = target.parent_path() / fmt::format(".{}.tmp{}", target.filename().string(), getpid());
  std::error_code ec;
  fs::remove_all(tmp, ec);  // this pid's own name: a leftover of an earlier process with the same pid
  if (!fs::create_directory(tmp, ec) || ec)
    throw std::runtime_error(fmt::format("{}: cannot create folder: {}", tmp.string(), ec.message()));
  try {
    write(tmp);
    check_packing_target(dir_str, replace);  // again: the target may have changed while writing
    if (fs::exists(target)) {
      const fs::path old = target.parent_path() / fmt::format(".{}.old{}", target.filename().string(), getpid());
      fs::remove_all(old, ec);
      fs::rename(target, old);
      try {
        fs::rename(tmp, target);
      } catch (...) {
        fs::rename(old, target, ec);  // put the previous packing back
        throw;
      }
      fs::remove_all(old, ec);
    } else {
      fs::rename(tmp, target);
    }
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace fdem
