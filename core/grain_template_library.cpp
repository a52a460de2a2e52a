#include "core/grain_template_library.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <type_traits>

#include <fmt/format.h>

#include "core/atomic_file.h"

namespace fdem {

namespace {
constexpr const char* kMagic = "fdem_template_library";
constexpr int kVersion = 1;
}  // namespace

TemplateEntry make_template_entry(int id, const Polygon& contour, double r0,
                                  std::vector<Circle> circles, double thickness, double density) {
  if (!(r0 > 0.0)) throw std::invalid_argument(fmt::format("template {}: r0 = {} must be > 0", id, r0));
  const PolygonProperties pp = polygon_properties(contour);
  if (pp.area <= 0.0)
    throw std::invalid_argument(fmt::format("template {}: contour must be counter-clockwise (area {})", id, pp.area));
  if (pp.centroid.norm() > 1e-9 * r0)
    throw std::invalid_argument(fmt::format(
        "template {}: contour is not centred on its area centroid (centroid at {:.3g}, {:.3g})", id,
        pp.centroid.x(), pp.centroid.y()));
  TemplateEntry e;
  e.id = id;
  e.r0 = r0;
  e.thickness = thickness;
  e.density = density;
  e.area = pp.area;
  e.body = prism_properties(pp, thickness, density);
  e.contour = contour;
  e.circles = std::move(circles);
  return e;
}

void write_template_library(const std::string& path, const std::vector<TemplateEntry>& entries) {
  std::set<int> ids;
  for (const TemplateEntry& e : entries) {
    if (e.id < 0 || !ids.insert(e.id).second)
      throw std::invalid_argument(fmt::format("{}: template id {} is negative or repeated", path, e.id));
    if (e.circles.empty() || e.contour.size() < 3)
      throw std::invalid_argument(fmt::format("{}: template {} has no circles or fewer than 3 contour points", path, e.id));
  }
  write_file_atomically(path, [&](std::ostream& out) {
    // fmt's "{}" prints the shortest representation that reads back to the same double,
    // so a round trip is exact and the bytes depend only on the values.
    out << fmt::format("{} {}\n# docs/formats.md, section 'Template library'. SI units; grain frame.\n", kMagic, kVersion);
    out << fmt::format("count {}\n", entries.size());
    for (const TemplateEntry& e : entries) {
      const double* I = e.body.inertia_tensor;
      out << fmt::format(
          "template {} r0 {} thickness {} density {} area {} mass {} inertia {} {} {} {} {} {} contour {} circles {}\n",
          e.id, e.r0, e.thickness, e.density, e.area, e.body.mass, I[0], I[1], I[2], I[3], I[4], I[5],
          e.contour.size(), e.circles.size());
      for (const Vec2& p : e.contour) out << fmt::format("{} {}\n", p.x(), p.y());
      for (const Circle& c : e.circles) out << fmt::format("{} {} {}\n", c.c.x(), c.c.y(), c.r);
    }
  });
}

namespace {

// Whitespace-separated tokens of one line.
struct Tokens {
  const char* p;
  const char* end;
  // Next token, empty at the end of the line.
  std::string_view next() {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
    const char* b = p;
    while (p < end && *p != ' ' && *p != '\t' && *p != '\r') ++p;
    return {b, static_cast<std::size_t>(p - b)};
  }
};

// Reads one line at a time and reports errors with the file and line number. The file
// is read whole and parsed with strtod/strtol (a packing's library has ~300k lines).
class LineReader {
 public:
  explicit LineReader(const std::string& path) : path_(path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw std::runtime_error(fmt::format("{}: cannot open template library", path));
    text_.resize(static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg())));
    in.seekg(0);
    if (!in.read(text_.data(), static_cast<std::streamsize>(text_.size())))
      throw std::runtime_error(fmt::format("{}: cannot read template library", path));
  }
  // Next line that is neither blank nor a '#' comment; throws at end of file.
  Tokens next(const char* expecting) {
    while (pos_ < text_.size()) {
      const std::size_t nl = text_.find('\n', pos_);
      const std::size_t e = nl == std::string::npos ? text_.size() : nl;
      const char* b = text_.data() + pos_;
      const char* end = text_.data() + e;
      pos_ = nl == std::string::npos ? text_.size() : nl + 1;
      ++lineno_;
      Tokens t{b, end};
      Tokens probe = t;
      const std::string_view first = probe.next();
      if (first.empty() || first.front() == '#') continue;
      return t;
    }
    fail(fmt::format("unexpected end of file, expecting {}", expecting));
  }
  int line() const { return lineno_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("{}:{}: {}", path_, lineno_, what));
  }
  template <class T>
  T value(Tokens& ls, const char* name) {
    const std::string_view view = ls.next();
    if (view.empty()) fail(fmt::format("cannot read {}", name));
    T v{};
    if constexpr (std::is_floating_point_v<T>) {
      const auto [end, ec] = std::from_chars(view.data(), view.data() + view.size(), v);
      if (ec == std::errc() && end == view.data() + view.size() && std::isfinite(v)) return v;
    }
    const std::string tok(view);  // what from_chars does not take ('+', hex, ...)
    char* stop = nullptr;
    errno = 0;
    if constexpr (std::is_floating_point_v<T>) {
      v = static_cast<T>(std::strtod(tok.c_str(), &stop));
      if (*stop != '\0') fail(fmt::format("cannot read {} from '{}'", name, tok));
      if (!std::isfinite(v) || errno == ERANGE) fail(fmt::format("{} is not finite", name));
    } else {
      const long long l = std::strtoll(tok.c_str(), &stop, 10);
      if (*stop != '\0' || errno == ERANGE || l < static_cast<long long>(std::numeric_limits<T>::min()) ||
          l > static_cast<long long>(std::numeric_limits<T>::max()))
        fail(fmt::format("cannot read {} from '{}'", name, tok));
      v = static_cast<T>(l);
    }
    return v;
  }
  void keyword(Tokens& ls, const char* kw) {
    const std::string_view w = ls.next();
    if (w != kw) fail(fmt::format("expected keyword '{}', got '{}'", kw, w));
  }
  void end_of_line(Tokens& ls) {
    const std::string_view extra = ls.next();
    if (!extra.empty()) fail(fmt::format("unexpected trailing '{}'", extra));
  }

 private:
  std::string path_;
  std::string text_;
  std::size_t pos_ = 0;
  int lineno_ = 0;
};

double positive(LineReader& r, Tokens& ls, const char* name) {
  const double v = r.value<double>(ls, name);
  if (!(v > 0.0)) r.fail(fmt::format("{} = {} must be > 0", name, v));
  return v;
}

}  // namespace

std::vector<TemplateEntry> read_template_library(const std::string& path) {
  LineReader rd(path);
  auto head = rd.next("header");
  rd.keyword(head, kMagic);
  const int version = rd.value<int>(head, "version");
  if (version != kVersion) rd.fail(fmt::format("version {} not supported (expected {})", version, kVersion));
  auto cl = rd.next("count line");
  rd.keyword(cl, "count");
  const long count = rd.value<long>(cl, "count");
  if (count < 0) rd.fail(fmt::format("count = {} must be >= 0", count));
  // Counts in the file size nothing before their lines are read: a count of 2^31 - 1
  // used to reserve or zero gigabytes (std::bad_alloc, or a minute and all the memory)
  // before "unexpected end of file" (docs/reliability.md section 5).
  std::vector<TemplateEntry> out;
  std::set<int> ids;
  for (long k = 0; k < count; ++k) {
    auto ls = rd.next("template line");
    TemplateEntry e;
    e.line = rd.line();
    rd.keyword(ls, "template");
    e.id = rd.value<int>(ls, "id");
    if (e.id < 0 || !ids.insert(e.id).second) rd.fail(fmt::format("template id {} is negative or repeated", e.id));
    rd.keyword(ls, "r0");
    e.r0 = positive(rd, ls, "r0");
    rd.keyword(ls, "thickness");
    e.thickness = positive(rd, ls, "thickness");
    rd.keyword(ls, "density");
    e.density = positive(rd, ls, "density");
    rd.keyword(ls, "area");
    e.area = positive(rd, ls, "area");
    rd.keyword(ls, "mass");
    e.body.mass = positive(rd, ls, "mass");
    rd.keyword(ls, "inertia");
    for (double& v : e.body.inertia_tensor) v = rd.value<double>(ls, "inertia component");
    e.body.inertia_zz = e.body.inertia_tensor[5];
    if (!(e.body.inertia_zz > 0.0)) rd.fail(fmt::format("Izz = {} must be > 0", e.body.inertia_zz));
    rd.keyword(ls, "contour");
    const long nc = rd.value<long>(ls, "contour point count");
    rd.keyword(ls, "circles");
    const long ns = rd.value<long>(ls, "circle count");
    rd.end_of_line(ls);
    if (nc < 3 || ns < 1) rd.fail(fmt::format("template {}: need >= 3 contour points and >= 1 circle (got {}, {})", e.id, nc, ns));
    for (long k = 0; k < nc; ++k) {
      auto pl = rd.next("contour point 'x y'");
      Vec2 p;
      p.x() = rd.value<double>(pl, "x");
      p.y() = rd.value<double>(pl, "y");
      rd.end_of_line(pl);
      e.contour.push_back(p);
    }
    for (long k = 0; k < ns; ++k) {
      auto pl = rd.next("circle 'x y r'");
      Circle c;
      c.c.x() = rd.value<double>(pl, "x");
      c.c.y() = rd.value<double>(pl, "y");
      c.r = positive(rd, pl, "r");
      rd.end_of_line(pl);
      e.circles.push_back(c);
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace fdem
