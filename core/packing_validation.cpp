#include "core/packing_validation.h"

#include "core/grain_template_library.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

namespace fdem {

std::string PackingProblem::message() const {
  return line > 0 ? fmt::format("{}:{}: {}", file, line, what) : fmt::format("{}: {}", file, what);
}

std::string problems_text(const std::vector<PackingProblem>& problems, std::size_t max_lines,
                          const std::string& indent) {
  std::string out;
  for (std::size_t k = 0; k < std::min(max_lines, problems.size()); ++k)
    out += indent + problems[k].message() + "\n";
  if (problems.size() > max_lines) out += fmt::format("{}... and {} more\n", indent, problems.size() - max_lines);
  return out;
}

namespace {

namespace fs = std::filesystem;

bool differs(double a, double b, double tol = kPackingRelTol) {
  return !(std::abs(a - b) <= tol * std::max(std::abs(a), std::abs(b)));
}

// Line (1-based) of the key path in the text of packing.json: each key is searched
// from the line of the one before ("key" followed by ':'); 0 if not found. Good
// enough for messages; nlohmann::json keeps no positions.
int json_line(const std::vector<std::string>& lines, std::initializer_list<const char*> path) {
  std::size_t from = 0;
  int found = 0;
  for (const char* key : path) {
    const std::string pat = std::string("\"") + key + "\"";
    bool ok = false;
    for (std::size_t i = from; i < lines.size() && !ok; ++i) {
      for (std::size_t pos = lines[i].find(pat); pos != std::string::npos; pos = lines[i].find(pat, pos + 1)) {
        std::size_t k = pos + pat.size();
        while (k < lines[i].size() && std::isspace(static_cast<unsigned char>(lines[i][k]))) ++k;
        if (k < lines[i].size() && lines[i][k] == ':') {
          found = static_cast<int>(i) + 1;
          from = i;
          ok = true;
          break;
        }
      }
    }
    if (!ok) return found;
  }
  return found;
}


std::string json_value(const nlohmann::json& j) { return j.dump(); }

// Problems collected for one folder.
struct Checker {
  std::string dir;
  std::vector<PackingProblem>& problems;
  std::string path(const std::string& name) const { return dir + "/" + name; }
  void add(const std::string& name, int line, std::string what) {
    problems.push_back({path(name), line, std::move(what)});
  }
};

const std::map<std::string, std::string>& standard_names() {
  static const std::map<std::string, std::string> names = {{"grains", "grains.csv"},
                                                           {"circles", "circles.csv"},
                                                           {"contours", "contours.csv"},
                                                           {"template_library", "template_library.txt"}};
  return names;
}

// packing.json on its own: format, format_version, the files it lists (which must exist).
void check_json(Checker& ck, const nlohmann::json& meta, const std::vector<std::string>& lines) {
  const std::string J = "packing.json";
  if (!meta.is_object()) {
    ck.add(J, 0, "is not a JSON object");
    return;
  }
  if (!meta.contains("format"))
    ck.add(J, 0, "missing \"format\" (expected \"fdem_packing\")");
  else if (!meta["format"].is_string() || meta["format"] != "fdem_packing")
    ck.add(J, json_line(lines, {"format"}),
           fmt::format("unknown \"format\" {} (expected \"fdem_packing\")", json_value(meta["format"])));
  if (!meta.contains("format_version"))
    ck.add(J, 0, "missing \"format_version\" (expected 1)");
  else if (!meta["format_version"].is_number_integer() || meta["format_version"].get<long>() != 1)
    ck.add(J, json_line(lines, {"format_version"}),
           fmt::format("unknown \"format_version\" {} (this version reads 1)", json_value(meta["format_version"])));
  if (!meta.contains("files")) return;
  const nlohmann::json& files = meta["files"];
  if (!files.is_object()) {
    ck.add(J, json_line(lines, {"files"}), fmt::format("\"files\" = {} is not an object of file names", json_value(files)));
    return;
  }
  for (const auto& [role, name] : files.items()) {
    const int line = json_line(lines, {"files", role.c_str()});
    if (!name.is_string()) {
      ck.add(J, line, fmt::format("files.{} = {} is not a file name", role, json_value(name)));
      continue;
    }
    const std::string n = name.get<std::string>();
    const auto std_name = standard_names().find(role);
    if (std_name != standard_names().end() && n != std_name->second) {
      ck.add(J, line, fmt::format("files.{} = \"{}\": this file must be named \"{}\"", role, n, std_name->second));
      continue;
    }
    if (n.empty() || n.find('/') != std::string::npos || n == "." || n == "..") {
      ck.add(J, line, fmt::format("files.{} = \"{}\" is not a file name in the folder", role, n));
      continue;
    }
    std::error_code ec;
    if (!fs::is_regular_file(ck.path(n), ec))
      ck.add(n, 0, fmt::format("missing, or not a regular file (packing.json:{} lists it as files.{})", line, role));
  }
}

// grains.csv against packing.json (mass) and the circles; without contours, the bounds
// the circles give on the inertia (each lies inside its grain).
void check_grains(Checker& ck, const Packing& p, bool have_contours) {
  const double rho_t = p.thickness * p.density;
  for (const PackingGrain& g : p.grains) {
    const double mass = g.area * rho_t;
    if (differs(g.mass, mass))
      ck.add("grains.csv", g.line,
             fmt::format("grain {}: mass {} differs from area·thickness·density = {}·{}·{} = {}", g.id, g.mass, g.area,
                         p.thickness, p.density, mass));
    if (have_contours) continue;  // the contour gives the exact values (check_contours)
    const double least = rho_t * g.area * g.area / (2 * M_PI);
    if (g.inertia < least * (1 - kPackingRelTol))
      ck.add("grains.csv", g.line,
             fmt::format("grain {}: inertia {} is below thickness·density·area²/(2π) = {}, the least polar moment "
                         "of any shape of its area (a disc's)", g.id, g.inertia, least));
    for (const PackingCircle& c : p.circles[g.id]) {
      const double d2 = (c.x - g.x) * (c.x - g.x) + (c.y - g.y) * (c.y - g.y);
      const double a = M_PI * c.r * c.r, j = rho_t * a * (0.5 * c.r * c.r + d2);
      if (a > g.area * (1 + kPackingRelTol))
        ck.add("circles.csv", c.line,
               fmt::format("circle of grain {} (r = {}): its area {} exceeds the grain's area {} (grains.csv:{}), "
                           "so it cannot lie inside the grain", g.id, c.r, a, g.area, g.line));
      else if (j > g.inertia * (1 + kPackingRelTol))
        ck.add("circles.csv", c.line,
               fmt::format("circle of grain {} (centre ({}, {}), r = {}, {} m from the centroid): its own polar moment "
                           "about the centroid, {}, exceeds the grain's inertia {} (grains.csv:{}), so it cannot lie "
                           "inside the grain", g.id, c.x, c.y, c.r, std::sqrt(d2), j, g.inertia, g.line));
    }
  }
}

// contours.csv: each contour against its grain and circles, then the exact overlap test.
// shift[i]: the lattice vector from the grain's (x, y) to its contour's image.
void check_contours(Checker& ck, PackingCheck& out, std::vector<Vec2>& shift) {
  const Packing& p = out.packing;
  const std::size_t n = p.grains.size();
  const double rho_t = p.thickness * p.density, box = std::max(p.Lx, p.Ly);
  shift.assign(n, Vec2(0, 0));
  bool drawable = true;  // every contour simple, counter-clockwise and smaller than the box
  for (std::size_t i = 0; i < n; ++i) {
    const PackingGrain& g = p.grains[i];
    const Polygon& poly = p.contours[i];
    const int cl = p.contour_lines[i];
    if (!polygon_is_simple(poly)) {
      ck.add("contours.csv", cl, fmt::format("grain {}: its contour ({} vertices) is not simple: edges cross", i, poly.size()));
      drawable = false;
      continue;
    }
    PolygonProperties pp;
    try {
      pp = polygon_properties(poly);
    } catch (const std::invalid_argument&) {
      pp.area = 0;
    }
    if (!(pp.area > 0)) {
      ck.add("contours.csv", cl, fmt::format("grain {}: its contour is clockwise or degenerate (signed area {})", i, pp.area));
      drawable = false;
      continue;
    }
    Vec2 d = pp.centroid - Vec2(g.x, g.y);
    shift[i] = {p.Lx * std::round(d.x() / p.Lx), p.Ly * std::round(d.y() / p.Ly)};
    d -= shift[i];
    if (differs(pp.area, g.area))
      ck.add("grains.csv", g.line,
             fmt::format("grain {}: area {} differs from its contour's area {} (contours.csv:{})", i, g.area, pp.area, cl));
    if (d.norm() > kPackingRelTol * g.r0)
      ck.add("grains.csv", g.line,
             fmt::format("grain {}: (x, y) = ({}, {}) is {} m from its contour's centroid ({}, {}) (contours.csv:{})", i,
                         g.x, g.y, d.norm(), pp.centroid.x(), pp.centroid.y(), cl));
    const double inertia = pp.polar_moment_centroid * rho_t;
    if (differs(g.inertia, inertia))
      ck.add("grains.csv", g.line,
             fmt::format("grain {}: inertia {} differs from its contour's polar moment·thickness·density = {} "
                         "(contours.csv:{})", i, g.inertia, inertia, cl));
    double mean = 0, reach = 0;
    for (const Vec2& v : poly) {
      const double r = (v - pp.centroid).norm();
      mean += r;
      reach = std::max(reach, r);
    }
    mean /= static_cast<double>(poly.size());
    if (!(std::abs(g.r0 - mean) <= kPackingR0Tol * mean))
      ck.add("grains.csv", g.line,
             fmt::format("grain {}: r0 = {} is not its contour's mean radius {} (contours.csv:{}; tolerance {} %)", i,
                         g.r0, mean, cl, 100 * kPackingR0Tol));
    if (reach > box) {
      ck.add("contours.csv", cl,
             fmt::format("grain {}: its contour reaches {} m from its centroid, more than the box ({} x {})", i, reach,
                         p.Lx, p.Ly));
      drawable = false;
      continue;
    }
    for (const PackingCircle& c : p.circles[i]) {
      const double outside = c.r - polygon_distance(poly, Vec2(c.x, c.y) + shift[i]).signed_inside();
      if (outside > kPackingRelTol * g.r0)
        ck.add("circles.csv", c.line,
               fmt::format("circle of grain {} (centre ({}, {}), r = {}) reaches {} m outside its grain's contour "
                           "(contours.csv:{})", i, c.x, c.y, c.r, outside, cl));
    }
  }
  if (!drawable) {
    ck.add("contours.csv", 0, "overlaps between grains not tested: some contours are unusable (see above)");
    return;
  }
  try {
    out.overlaps = find_overlaps(p.contours, p.Lx, p.Ly);
  } catch (const std::exception& e) {
    ck.add("contours.csv", 0, fmt::format("overlap test failed: {}", e.what()));
    return;
  }
  out.contours_checked = true;
  for (const Overlap& o : out.overlaps) {
    const int la = p.contour_lines[o.a], lb = p.contour_lines[o.b];
    if (o.a == o.b)
      ck.add("contours.csv", la,
             fmt::format("grain {} overlaps its own periodic image shifted by ({}, {}) box lengths", o.a, o.kx, o.ky));
    else
      ck.add("contours.csv", la,
             fmt::format("grains {} and {} overlap (contours from lines {} and {}; grain {}'s image shifted by ({}, {}) "
                         "box lengths)", o.a, o.b, la, lb, o.b, o.kx, o.ky));
  }
}

// template_library.txt against grains.csv, circles.csv and contours.csv.
void check_templates(Checker& ck, const Packing& p, bool have_contours, const std::vector<Vec2>& shift) {
  const std::string T = "template_library.txt";
  std::vector<TemplateEntry> lib;
  try {
    lib = read_template_library(ck.path(T));
  } catch (const std::exception& e) {
    // The reader's message is "path:line: what" or "path: what".
    std::string what = e.what();
    const std::string prefix = ck.path(T) + ":";
    int line = 0;
    if (what.rfind(prefix, 0) == 0) {
      what.erase(0, prefix.size());
      std::size_t k = 0;
      while (k < what.size() && std::isdigit(static_cast<unsigned char>(what[k]))) ++k;
      if (k > 0 && k < what.size() && what[k] == ':') {
        line = std::stoi(what.substr(0, k));
        what.erase(0, k + 1);
      }
      while (!what.empty() && what.front() == ' ') what.erase(0, 1);
    }
    ck.add(T, line, what);
    return;
  }
  const std::size_t n = p.grains.size();
  if (lib.size() != n) ck.add(T, 0, fmt::format("holds {} templates, grains.csv {} grains", lib.size(), n));
  std::vector<const TemplateEntry*> of(n, nullptr);
  for (const TemplateEntry& e : lib) {
    if (e.id < 0 || static_cast<std::size_t>(e.id) >= n)
      ck.add(T, e.line, fmt::format("template id {} is not a grain id (0..{}; template id = grain id)", e.id, n - 1));
    else
      of[e.id] = &e;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const PackingGrain& g = p.grains[i];
    const TemplateEntry* e = of[i];
    if (!e) {
      ck.add(T, 0, fmt::format("no template for grain {} (grains.csv:{}; template id = grain id)", i, g.line));
      continue;
    }
    const auto compare = [&](const char* what, double tv, double pv, const std::string& where) {
      if (differs(tv, pv))
        ck.add(T, e->line, fmt::format("template {}: {} = {} differs from {} = {} of {}", i, what, tv, what, pv, where));
    };
    const std::string gl = fmt::format("grains.csv:{}", g.line);
    compare("r0", e->r0, g.r0, gl);
    compare("area", e->area, g.area, gl);
    compare("mass", e->body.mass, g.mass, gl);
    compare("inertia Izz", e->body.inertia_zz, g.inertia, gl);
    compare("thickness", e->thickness, p.thickness, "packing.json");
    compare("density", e->density, p.density, "packing.json");
    // Its own contour gives its area, centroid (the origin) and polar moment.
    try {
      const PolygonProperties pp = polygon_properties(e->contour);
      if (differs(pp.area, e->area) || pp.centroid.norm() > kPackingRelTol * e->r0 ||
          differs(pp.polar_moment_centroid * e->thickness * e->density, e->body.inertia_zz))
        ck.add(T, e->line,
               fmt::format("template {}: its contour (area {}, centroid ({}, {}), polar moment·t·ρ {}) disagrees with "
                           "its area {}, origin and Izz {}", i, pp.area, pp.centroid.x(), pp.centroid.y(),
                           pp.polar_moment_centroid * e->thickness * e->density, e->area, e->body.inertia_zz));
    } catch (const std::invalid_argument& ex) {
      ck.add(T, e->line, fmt::format("template {}: {}", i, ex.what()));
    }
    const auto& cs = p.circles[i];
    if (e->circles.size() != cs.size()) {
      ck.add(T, e->line, fmt::format("template {} has {} circles, circles.csv {} for grain {} (first on line {})", i,
                                     e->circles.size(), cs.size(), i, cs.front().line));
    } else {
      for (std::size_t k = 0; k < cs.size(); ++k) {
        const Vec2 b = circle_in_grain_frame(g, cs[k]);
        if ((b - e->circles[k].c).norm() > kPackingRelTol * g.r0 || differs(cs[k].r, e->circles[k].r)) {
          ck.add(T, e->line,
                 fmt::format("template {}: circle {} ({}, {}) r = {} differs from circles.csv:{}, which is ({}, {}) "
                             "r = {} in the grain frame (theta = {})", i, k, e->circles[k].c.x(), e->circles[k].c.y(),
                             e->circles[k].r, cs[k].line, b.x(), b.y(), cs[k].r, g.theta));
          break;
        }
      }
    }
    if (!have_contours) continue;
    const Polygon& poly = p.contours[i];
    if (e->contour.size() != poly.size()) {
      ck.add(T, e->line, fmt::format("template {} has {} contour vertices, contours.csv {} (line {})", i,
                                     e->contour.size(), poly.size(), p.contour_lines[i]));
      continue;
    }
    const double co = std::cos(g.theta), si = std::sin(g.theta);
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Vec2& t = e->contour[k];
      const Vec2 w(co * t.x() - si * t.y() + g.x + shift[i].x(), si * t.x() + co * t.y() + g.y + shift[i].y());
      if ((w - poly[k]).norm() > kPackingRelTol * g.r0) {
        ck.add(T, e->line,
               fmt::format("template {}: contour vertex {} is at ({}, {}) in the world, contours.csv:{} has ({}, {})",
                           i, k, w.x(), w.y(), p.contour_lines[i] + static_cast<int>(k), poly[k].x(), poly[k].y()));
        break;
      }
    }
  }
}

// packing.json "stats" against the grains and circles.
void check_stats(Checker& ck, const Packing& p, const std::vector<std::string>& lines) {
  if (!p.meta.contains("stats") || !p.meta["stats"].is_object()) return;
  const nlohmann::json& st = p.meta["stats"];
  const std::string J = "packing.json";
  const std::size_t n = p.grains.size();
  const auto number = [&](const nlohmann::json& obj, const char* key, double& v) {
    if (!obj.contains(key)) return false;
    if (!obj[key].is_number()) {
      ck.add(J, json_line(lines, {"stats", key}), fmt::format("stats: \"{}\" = {} is not a number", key, json_value(obj[key])));
      return false;
    }
    v = obj[key].get<double>();
    return true;
  };
  const auto check_distribution = [&](const char* key, const std::vector<double>& values, bool per_grain) {
    if (!st.contains(key) || !st[key].is_object() || values.empty()) return;
    const nlohmann::json& d = st[key];
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    double mean = 0;
    for (double v : values) mean += v;
    mean /= static_cast<double>(values.size());
    double smin = 0, smax = 0, smean = 0;
    const bool has_min = number(d, "min", smin), has_max = number(d, "max", smax);
    bool outside = false;
    if (per_grain && has_min && has_max)
      for (std::size_t i = 0; i < n; ++i)
        if (values[i] < smin * (1 - kPackingRelTol) || values[i] > smax * (1 + kPackingRelTol)) {
          ck.add("grains.csv", p.grains[i].line,
                 fmt::format("grain {}: {} = {} is outside [{}, {}], the range that packing.json stats.{} gives", i, key,
                             values[i], smin, smax, key));
          outside = true;
        }
    if (!outside && has_min && differs(smin, *lo))
      ck.add(J, json_line(lines, {"stats", key, "min"}),
             fmt::format("stats.{}.min = {}, but the smallest is {} (grain {})", key, smin, *lo, lo - values.begin()));
    if (!outside && has_max && differs(smax, *hi))
      ck.add(J, json_line(lines, {"stats", key, "max"}),
             fmt::format("stats.{}.max = {}, but the largest is {} (grain {})", key, smax, *hi, hi - values.begin()));
    if (number(d, "mean", smean) && differs(smean, mean))
      ck.add(J, json_line(lines, {"stats", key, "mean"}), fmt::format("stats.{}.mean = {}, but the mean is {}", key, smean, mean));
  };
  std::vector<double> r0, counts;
  double area = 0;
  for (const PackingGrain& g : p.grains) {
    r0.push_back(g.r0);
    counts.push_back(static_cast<double>(p.circles[g.id].size()));
    area += g.area;
  }
  check_distribution("r0", r0, true);
  check_distribution("circles_per_grain", counts, false);
  double phi = 0;
  if (number(st, "solid_fraction", phi) && differs(phi, area / (p.Lx * p.Ly)))
    ck.add(J, json_line(lines, {"stats", "solid_fraction"}),
           fmt::format("stats.solid_fraction = {}, but the grains' areas give {} (sum {} / box {} x {})", phi,
                       area / (p.Lx * p.Ly), area, p.Lx, p.Ly));
}

}  // namespace

PackingCheck check_packing(const std::string& dir, const PackingCheckOptions& opt) {
  PackingCheck out;
  Checker ck{dir, out.problems};
  std::vector<std::string> lines;
  nlohmann::json meta;
  {
    std::ifstream in(ck.path("packing.json"));
    if (!in) {
      ck.add("packing.json", 0, "cannot open file");
      return out;
    }
    std::stringstream text;
    text << in.rdbuf();
    for (std::string line; std::getline(text, line);) lines.push_back(line);
    try {
      meta = nlohmann::json::parse(text.str());
    } catch (const nlohmann::json::exception& e) {
      ck.add("packing.json", 0, fmt::format("invalid JSON: {}", e.what()));
      return out;
    }
  }
  check_json(ck, meta, lines);
  std::error_code ec;
  const bool have_contours = fs::exists(ck.path("contours.csv"), ec);
  const bool lists_contours = meta.is_object() && meta.contains("files") && meta["files"].is_object() &&
                              meta["files"].contains("contours");  // then check_json names it if missing
  if (!have_contours && opt.require_contours && !lists_contours)
    ck.add("contours.csv", 0, "missing (the contours are what is checked for overlaps)");
  const bool have_templates = fs::exists(ck.path("template_library.txt"), ec);
  try {
    out.packing = read_packing(dir, {have_contours});
  } catch (const PackingError& e) {
    out.problems.push_back({e.file, e.line, e.problem});
    return out;
  } catch (const std::exception& e) {
    ck.add("packing.json", 0, e.what());
    return out;
  }
  out.readable = true;
  check_grains(ck, out.packing, have_contours);
  std::vector<Vec2> shift(out.packing.grains.size(), Vec2(0, 0));
  if (have_contours) check_contours(ck, out, shift);
  if (have_templates) check_templates(ck, out.packing, have_contours, shift);
  check_stats(ck, out.packing, lines);
  return out;
}

}  // namespace fdem
