#include "core/packing_reader.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

namespace fdem {

namespace {

[[noreturn]] void fail(const std::string& file, int line, const std::string& what) {
  throw PackingError(file, line, what);
}

// The CSV reader's rules (core/csv_table.h), its errors passed on as PackingError.
void read_columns(const std::string& path, const std::vector<std::string>& columns,
                  const std::function<void(int, const std::vector<double>&)>& row) {
  try {
    for_each_csv_row(path, columns, {}, row);
  } catch (const CsvError& e) {
    throw PackingError(e.file, e.line, e.problem);
  }
}

int as_id(const std::string& path, int line, double v, std::size_t n) {
  if (v != std::floor(v) || v < 0 || v >= static_cast<double>(n))
    fail(path, line, fmt::format("id {} is not a grain id (0..{})", v, n == 0 ? 0 : n - 1));
  return static_cast<int>(v);
}

double positive_number(const nlohmann::json& j, const std::string& key, const std::string& path) {
  if (!j.contains(key) || !j[key].is_number())
    fail(path, 0, fmt::format("missing or non-numeric key \"{}\"", key));
  const double v = j[key].get<double>();
  if (!std::isfinite(v) || !(v > 0)) fail(path, 0, fmt::format("\"{}\" = {} must be > 0", key, v));
  return v;
}

// JSON whose objects have distinct keys. nlohmann::json keeps the last of two equal keys
// without a word, so a packing.json giving "Lx" twice would be read as whichever came last.
nlohmann::json parse_with_distinct_keys(std::istream& in, const std::string& path) {
  using Event = nlohmann::json::parse_event_t;
  struct Object {
    std::string where;  // for the message
    std::set<std::string> keys;
  };
  std::vector<Object> open;
  std::string last_key;  // the key whose value comes next ("" in an array)
  return nlohmann::json::parse(in, [&](int, Event event, nlohmann::json& parsed) {
    if (event == Event::object_start) {
      open.push_back({open.empty()       ? "the top-level object"
                      : last_key.empty() ? "an object in an array"
                                         : "the object \"" + last_key + "\"",
                      {}});
    } else if (event == Event::object_end) {
      open.pop_back();
      last_key.clear();
    } else if (event == Event::array_start) {
      last_key.clear();
    } else if (event == Event::key) {
      last_key = parsed.get<std::string>();
      if (!open.back().keys.insert(last_key).second)
        fail(path, 0, fmt::format("key \"{}\" appears twice in {}; which of its values is meant is unknown",
                                  last_key, open.back().where));
    }
    return true;
  });
}

}  // namespace

PackingSample read_packing_sample(const std::string& dir) {
  PackingSample p;
  const std::string json_path = dir + "/packing.json";
  {
    std::ifstream in(json_path);
    if (!in) fail(json_path, 0, "cannot open file");
    try {
      p.meta = parse_with_distinct_keys(in, json_path);
    } catch (const nlohmann::json::exception& e) {
      fail(json_path, 0, fmt::format("invalid JSON: {}", e.what()));
    }
  }
  p.Lx = positive_number(p.meta, "Lx", json_path);
  p.Ly = positive_number(p.meta, "Ly", json_path);
  p.thickness = positive_number(p.meta, "thickness", json_path);
  p.density = positive_number(p.meta, "density", json_path);
  const double n_json = positive_number(p.meta, "n_grains", json_path);
  if (n_json != std::floor(n_json)) fail(json_path, 0, fmt::format("n_grains = {} is not an integer", n_json));
  p.n_grains = n_json;
  return p;
}

Packing read_packing(const std::string& dir, const PackingReadOptions& opt) {
  Packing p;
  const std::string json_path = dir + "/packing.json";
  PackingSample sample = read_packing_sample(dir);
  p.Lx = sample.Lx;
  p.Ly = sample.Ly;
  p.thickness = sample.thickness;
  p.density = sample.density;
  p.meta = std::move(sample.meta);
  const double n_json = sample.n_grains;
  const std::string grains_path = dir + "/grains.csv";
  // n_grains sizes the tables below: first bound it by what grains.csv can hold, a row
  // taking at least 16 bytes (8 one-character fields, 7 commas, the line end). n_grains
  // = 1e8 took 8 GB and a minute before "20 grains", 2^31 - 1 gave "std::bad_alloc",
  // 1e100 overflowed the conversion to an integer ("n_grains = 0"); docs/reliability.md
  // section 5.
  std::error_code size_error;
  const std::uintmax_t grains_bytes = std::filesystem::file_size(grains_path, size_error);
  if (size_error) fail(grains_path, 0, "cannot open file");
  if (n_json > static_cast<double>(grains_bytes / 16))
    fail(json_path, 0, fmt::format("n_grains = {} is more than {} can hold ({} bytes, at most {} rows)", n_json,
                                   grains_path, grains_bytes, grains_bytes / 16));
  const auto n = static_cast<std::size_t>(n_json);

  p.grains.resize(n);
  std::vector<int> seen_line(n, 0);
  std::size_t rows = 0;
  read_columns(
      grains_path, {"id", "x", "y", "theta", "r0", "area", "mass", "inertia"},
      [&](int line, const std::vector<double>& v) {
        ++rows;
        if (rows > n) fail(grains_path, line, fmt::format("more grains than n_grains = {} of packing.json", n));
        const int id = as_id(grains_path, line, v[0], n);
        if (seen_line[id]) fail(grains_path, line, fmt::format("duplicate grain id {} (first on line {})", id, seen_line[id]));
        seen_line[id] = line;
        if (!(v[1] >= 0 && v[1] < p.Lx && v[2] >= 0 && v[2] < p.Ly))
          fail(grains_path, line, fmt::format("centroid ({}, {}) outside [0,{})x[0,{})", v[1], v[2], p.Lx, p.Ly));
        static const char* names[] = {"r0", "area", "mass", "inertia"};
        for (int k = 0; k < 4; ++k)
          if (!(v[4 + k] > 0)) fail(grains_path, line, fmt::format("{} = {} must be > 0", names[k], v[4 + k]));
        p.grains[id] = {id, v[1], v[2], v[3], v[4], v[5], v[6], v[7], line};
      });
  if (rows != n) fail(grains_path, 0, fmt::format("{} grains, packing.json says n_grains = {}", rows, n));

  const std::string circles_path = dir + "/circles.csv";
  p.circles.assign(n, {});
  read_columns(circles_path, {"id", "x", "y", "r"}, [&](int line, const std::vector<double>& v) {
    const int id = as_id(circles_path, line, v[0], n);
    if (!(v[3] > 0)) fail(circles_path, line, fmt::format("radius r = {} must be > 0", v[3]));
    p.circles[id].push_back({id, v[1], v[2], v[3], line});
  });
  for (std::size_t i = 0; i < n; ++i)
    if (p.circles[i].empty()) fail(circles_path, 0, fmt::format("grain {} has no circle", i));

  if (opt.contours) {
    const std::string contours_path = dir + "/contours.csv";
    p.contours.assign(n, {});
    p.contour_lines.assign(n, 0);
    read_columns(contours_path, {"id", "x", "y"}, [&](int line, const std::vector<double>& v) {
      const int id = as_id(contours_path, line, v[0], n);
      if (p.contours[id].empty()) p.contour_lines[id] = line;
      p.contours[id].emplace_back(v[1], v[2]);
    });
    for (std::size_t i = 0; i < n; ++i)
      if (p.contours[i].size() < 3)
        fail(contours_path, 0, fmt::format("grain {} has {} contour vertices, need >= 3", i, p.contours[i].size()));
  }
  return p;
}

Vec2 circle_in_grain_frame(const PackingGrain& g, const PackingCircle& c) {
  const double co = std::cos(g.theta), si = std::sin(g.theta);
  const Vec2 d(c.x - g.x, c.y - g.y);
  return {co * d.x() + si * d.y(), -si * d.x() + co * d.y()};
}

}  // namespace fdem
