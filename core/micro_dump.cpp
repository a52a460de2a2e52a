#include "core/micro_dump.h"

#include "core/atomic_file.h"

#include <fmt/format.h>

#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <sstream>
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

// Reads a dump's header and column line, then hands each data line to `row`.
template <class Row>
CellHeader read_dump(const std::string& path, const char* kind, const char* columns,
                     std::size_t n_fields, Row row) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open micromechanics dump " + path);
  const auto fail = [&](std::size_t line, const std::string& what) {
    throw std::runtime_error(fmt::format("{}:{}: {}", path, line, what));
  };
  std::string line;
  CellHeader cell;
  std::getline(in, line);
  char tag[32] = {0};
  if (std::sscanf(line.c_str(), "# fdem %31s step=%" SCNd64 " lx=%lf ly=%lf thickness=%lf", tag,
                  &cell.step, &cell.lx, &cell.ly, &cell.thickness) != 5 ||
      std::string(tag) != kind)
    fail(1, fmt::format("expected '# fdem {} step=S lx=LX ly=LY thickness=T', got '{}'",
                        kind, line));
  std::getline(in, line);
  if (line != columns) fail(2, fmt::format("expected columns '{}', got '{}'", columns, line));
  std::vector<std::string> fields;
  for (std::size_t number = 3; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    fields.clear();
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
    if (fields.size() != n_fields)
      fail(number, fmt::format("{} fields instead of {} in '{}'", fields.size(), n_fields, line));
    try {
      row(fields);
    } catch (const std::logic_error&) {  // std::stod / std::stoll on a non-number
      fail(number, fmt::format("not a number in '{}'", line));
    }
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

ContactDump read_contact_dump(const std::string& path) {
  ContactDump dump;
  dump.cell = read_dump(path, "contacts", kContactColumns, 12, [&](const auto& f) {
    Contact c;
    c.body_p = std::stoll(f[0]);
    c.body_q = std::stoll(f[1]);
    c.sphere_p = std::stoll(f[2]);
    c.sphere_q = std::stoll(f[3]);
    c.normal = {std::stod(f[4]), std::stod(f[5])};
    c.force = {std::stod(f[6]), std::stod(f[7])};
    c.branch = {std::stod(f[8]), std::stod(f[9])};
    c.contact_point = {std::stod(f[10]), std::stod(f[11])};
    dump.contacts.push_back(c);
  });
  return dump;
}

GrainDump read_grain_dump(const std::string& path) {
  GrainDump dump;
  dump.cell = read_dump(path, "grains", kGrainColumns, 5, [&](const auto& f) {
    dump.grains.push_back({std::stoll(f[0]), std::stod(f[1]), std::stod(f[2]),
                           std::stod(f[3]), std::stod(f[4])});
  });
  return dump;
}

}  // namespace fdem
