#include "core/packing_reader.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

namespace fdem {

namespace {

[[noreturn]] void fail(const std::string& file, int line, const std::string& what) {
  throw std::runtime_error(line > 0 ? fmt::format("{}:{}: {}", file, line, what)
                                    : fmt::format("{}: {}", file, what));
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream ss(line);
  while (std::getline(ss, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  std::size_t b = 0;
  while (b < s.size() && (s[b] == ' ' || s[b] == '\t')) ++b;
  return s.substr(b);
}

// Reads a CSV whose header holds at least `columns`; calls row(line, values) with the
// values of those columns, in the order asked, for every non-empty data line.
void read_csv_columns(const std::string& path, const std::vector<std::string>& columns,
                      const std::function<void(int, const std::vector<double>&)>& row) {
  std::ifstream in(path);
  if (!in) fail(path, 0, "cannot open file");
  std::string line;
  if (!std::getline(in, line)) fail(path, 1, "empty file, expected a header line");
  const auto header = split_commas(trimmed(line));
  std::vector<std::size_t> index;
  for (const auto& c : columns) {
    std::size_t k = 0;
    while (k < header.size() && trimmed(header[k]) != c) ++k;
    if (k == header.size()) fail(path, 1, fmt::format("missing column '{}' in header '{}'", c, line));
    index.push_back(k);
  }
  std::vector<double> values(columns.size());
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    line = trimmed(line);
    if (line.empty()) continue;
    const auto fields = split_commas(line);
    if (fields.size() != header.size())
      fail(path, lineno, fmt::format("{} fields, header has {}", fields.size(), header.size()));
    for (std::size_t j = 0; j < index.size(); ++j) {
      const std::string f = trimmed(fields[index[j]]);
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(f.c_str(), &end);
      if (f.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        fail(path, lineno, fmt::format("column '{}': '{}' is not a finite number", columns[j], f));
      values[j] = v;
    }
    row(lineno, values);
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

}  // namespace

Packing read_packing(const std::string& dir, const PackingReadOptions& opt) {
  Packing p;
  const std::string json_path = dir + "/packing.json";
  {
    std::ifstream in(json_path);
    if (!in) fail(json_path, 0, "cannot open file");
    try {
      in >> p.meta;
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
  const auto n = static_cast<std::size_t>(n_json);

  const std::string grains_path = dir + "/grains.csv";
  p.grains.resize(n);
  std::vector<int> seen_line(n, 0);
  std::size_t rows = 0;
  read_csv_columns(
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
        p.grains[id] = {id, v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
      });
  if (rows != n) fail(grains_path, 0, fmt::format("{} grains, packing.json says n_grains = {}", rows, n));

  const std::string circles_path = dir + "/circles.csv";
  p.circles.assign(n, {});
  read_csv_columns(circles_path, {"id", "x", "y", "r"}, [&](int line, const std::vector<double>& v) {
    const int id = as_id(circles_path, line, v[0], n);
    if (!(v[3] > 0)) fail(circles_path, line, fmt::format("radius r = {} must be > 0", v[3]));
    p.circles[id].push_back({id, v[1], v[2], v[3]});
  });
  for (std::size_t i = 0; i < n; ++i)
    if (p.circles[i].empty()) fail(circles_path, 0, fmt::format("grain {} has no circle", i));

  if (opt.contours) {
    const std::string contours_path = dir + "/contours.csv";
    p.contours.assign(n, {});
    read_csv_columns(contours_path, {"id", "x", "y"}, [&](int line, const std::vector<double>& v) {
      p.contours[as_id(contours_path, line, v[0], n)].emplace_back(v[1], v[2]);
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
