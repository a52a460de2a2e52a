#include "core/micro_dump.h"

#include "core/atomic_file.h"

#include <fmt/format.h>

#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <utility>
#include <vector>
#include <stdexcept>

namespace fdem {

namespace {

const char* const kContactColumns =
    "body_p,body_q,sphere_p,sphere_q,nx,ny,fx,fy,branch_x,branch_y,cpoint_x,cpoint_y";
const char* const kGrainColumns = "id,x,y,angle,rotation";

std::string header_line(const char* kind, const CellHeader& c) {
  return fmt::format("# fdem {} step={} lx={:.17g} ly={:.17g} thickness={:.17g}\n", kind,
                     c.step, c.lx, c.ly, c.thickness);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

// Reads a dump's header and column line, then hands each data line's values to `row`:
// the first `n_int` columns as integers, the others as finite doubles. Every problem
// is reported as "path:line: what".
template <class Row>
CellHeader read_dump(const std::string& path, const char* kind, const char* columns, std::size_t n_int, Row row,
                     std::vector<std::size_t>* lines) {
  if (lines) lines->clear();
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open micromechanics dump", path));
  const auto fail = [&](std::size_t line, const std::string& what) {
    throw std::runtime_error(fmt::format("{}:{}: {}", path, line, what));
  };
  const auto next_line = [&](std::string& line) {
    if (!std::getline(in, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF
    return true;
  };
  std::string line;
  CellHeader cell;
  if (!next_line(line)) fail(1, fmt::format("empty file, expected '# fdem {} step=S lx=LX ly=LY thickness=T'", kind));
  char tag[32] = {0};
  int consumed = 0;
  if (std::sscanf(line.c_str(), "# fdem %31s step=%" SCNd64 " lx=%lf ly=%lf thickness=%lf%n", tag, &cell.step,
                  &cell.lx, &cell.ly, &cell.thickness, &consumed) != 5 ||
      std::string(tag) != kind || line.find_first_not_of(" \t", consumed) != std::string::npos)
    fail(1, fmt::format("expected '# fdem {} step=S lx=LX ly=LY thickness=T', got '{}'", kind, line));
  if (cell.step < 0) fail(1, fmt::format("step = {} must be >= 0", cell.step));
  for (const auto& [name, v] : {std::pair<const char*, double>{"lx", cell.lx}, {"ly", cell.ly}, {"thickness", cell.thickness}})
    if (!std::isfinite(v) || !(v > 0.0)) fail(1, fmt::format("{} = {} must be finite and > 0", name, v));
  if (!next_line(line) || line != columns) fail(2, fmt::format("expected columns '{}', got '{}'", columns, line));
  const std::vector<std::string> names = split(columns);
  std::vector<std::int64_t> ints(n_int);
  std::vector<double> reals(names.size() - n_int);
  for (std::size_t number = 3; next_line(line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != names.size())
      fail(number, fmt::format("{} fields instead of {} in '{}'", fields.size(), names.size(), line));
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const std::string& f = fields[k];
      char* end = nullptr;
      errno = 0;
      if (k < n_int) {
        const long long v = std::strtoll(f.c_str(), &end, 10);
        if (f.empty() || *end != '\0' || errno == ERANGE)
          fail(number, fmt::format("column '{}': '{}' is not an integer", names[k], f));
        ints[k] = v;
      } else {
        const double v = std::strtod(f.c_str(), &end);
        if (f.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
          fail(number, fmt::format("column '{}': '{}' is not a finite number", names[k], f));
        reals[k - n_int] = v;
      }
    }
    row(ints, reals);
    if (lines) lines->push_back(number);
  }
  return cell;
}

}  // namespace

std::string contact_dump_name(std::int64_t step) { return fmt::format("contacts.{}.csv", step); }
std::string grain_dump_name(std::int64_t step) { return fmt::format("grains.{}.csv", step); }

void write_contact_dump(const std::string& path, const ContactDump& dump) {
  std::string text = header_line("contacts", dump.cell) + kContactColumns + "\n";
  for (const Contact& c : dump.contacts)
    text += fmt::format("{},{},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
                        c.body_p, c.body_q, c.sphere_p, c.sphere_q, c.normal.x(), c.normal.y(),
                        c.force.x(), c.force.y(), c.branch.x(), c.branch.y(),
                        c.contact_point.x(), c.contact_point.y());
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

void write_grain_dump(const std::string& path, const GrainDump& dump) {
  std::string text = header_line("grains", dump.cell) + kGrainColumns + "\n";
  for (const GrainRecord& g : dump.grains)
    text += fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g}\n", g.id, g.x, g.y, g.angle,
                        g.rotation);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

ContactDump read_contact_dump(const std::string& path, std::vector<std::size_t>* lines) {
  ContactDump dump;
  dump.cell = read_dump(path, "contacts", kContactColumns, 4, [&](const auto& i, const auto& r) {
    Contact c;
    c.body_p = i[0];
    c.body_q = i[1];
    c.sphere_p = i[2];
    c.sphere_q = i[3];
    c.normal = {r[0], r[1]};
    c.force = {r[2], r[3]};
    c.branch = {r[4], r[5]};
    c.contact_point = {r[6], r[7]};
    dump.contacts.push_back(c);
  }, lines);
  return dump;
}

GrainDump read_grain_dump(const std::string& path, std::vector<std::size_t>* lines) {
  GrainDump dump;
  dump.cell = read_dump(path, "grains", kGrainColumns, 1, [&](const auto& i, const auto& r) {
    dump.grains.push_back({i[0], r[0], r[1], r[2], r[3]});
  }, lines);
  return dump;
}

}  // namespace fdem
