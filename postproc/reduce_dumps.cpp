#include "postproc/reduce_dumps.h"

#include "core/atomic_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace fdem {

namespace fs = std::filesystem;

std::vector<std::int64_t> dump_steps(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw std::runtime_error(fmt::format("{}: dump directory does not exist (or is not a directory)", dir));
  const std::regex name(R"((contacts|grains)\.(\d+)\.csv)");
  std::map<std::int64_t, int> found;  // step -> bit 1: contacts, bit 2: grains
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::smatch match;
    const std::string file = entry.path().filename().string();
    if (!std::regex_match(file, match, name)) continue;
    const std::string digits = match[2].str();
    if (digits.size() > 18)
      throw std::runtime_error(fmt::format("{}: step {} is too large", entry.path().string(), digits));
    found[std::stoll(digits)] |= match[1].str() == "contacts" ? 1 : 2;
  }
  std::vector<std::int64_t> steps;
  for (const auto& [step, have] : found) {
    // A step with one file of its pair is a lost or half-copied dump: say so, never skip it.
    if (have == 1)
      throw std::runtime_error(fmt::format("{}: no {} next to it (every dumped step needs both files)",
                                           (fs::path(dir) / contact_dump_name(step)).string(), grain_dump_name(step)));
    if (have == 2)
      throw std::runtime_error(fmt::format("{}: no {} next to it (every dumped step needs both files)",
                                           (fs::path(dir) / grain_dump_name(step)).string(), contact_dump_name(step)));
    steps.push_back(step);
  }
  return steps;
}

ReducedStep reduce_dump_step(const std::string& dir, std::int64_t step) {
  const std::string contacts_path = (fs::path(dir) / contact_dump_name(step)).string();
  const std::string grains_path = (fs::path(dir) / grain_dump_name(step)).string();
  for (const std::string& p : {contacts_path, grains_path})
    if (!fs::is_regular_file(p))
      throw std::runtime_error(fmt::format("{}: step {} was asked for, but this dump file does not exist", p, step));
  std::vector<std::size_t> contact_lines, grain_lines;
  ContactDump contacts = read_contact_dump(contacts_path, &contact_lines);
  const GrainDump grains = read_grain_dump(grains_path, &grain_lines);
  const CellHeader& a = contacts.cell;
  const CellHeader& b = grains.cell;
  if (a.step != step)
    throw std::runtime_error(fmt::format("{}:1: header says step {}, the file name step {}", contacts_path, a.step, step));
  if (b.step != step)
    throw std::runtime_error(fmt::format("{}:1: header says step {}, the file name step {}", grains_path, b.step, step));
  if (a.lx != b.lx || a.ly != b.ly || a.thickness != b.thickness)
    throw std::runtime_error(fmt::format(
        "{}:1: header (step {} lx {} ly {} t {}) disagrees with {}:1 (step {} lx {} ly {} t {})", contacts_path, a.step,
        a.lx, a.ly, a.thickness, grains_path, b.step, b.lx, b.ly, b.thickness));
  // What compute_micromechanics() would refuse without a line number, and centres that
  // fix fdem/dump cannot write (it wraps them into the cell): a dump of another cell.
  std::map<std::int64_t, std::size_t> line_of_body;
  for (std::size_t k = 0; k < grains.grains.size(); ++k) {
    const GrainRecord& g = grains.grains[k];
    const auto [it, fresh] = line_of_body.emplace(g.id, grain_lines[k]);
    if (!fresh)
      throw std::runtime_error(fmt::format("{}:{}: body id {} repeats line {}", grains_path, grain_lines[k], g.id,
                                           it->second));
    for (const auto& [axis, v, length] : {std::tuple{"x", g.x, b.lx}, std::tuple{"y", g.y, b.ly}})
      if (!(v >= 0.0 && v < length))
        throw std::runtime_error(fmt::format("{}:{}: body {} has {} = {}, outside the cell [0, {}) (dumped centres are "
                                             "wrapped into it)", grains_path, grain_lines[k], g.id, axis, v, length));
  }
  for (std::size_t k = 0; k < contacts.contacts.size(); ++k) {
    const Contact& c = contacts.contacts[k];
    if (c.body_p == c.body_q)
      throw std::runtime_error(fmt::format("{}:{}: contact of body {} with itself", contacts_path, contact_lines[k], c.body_p));
    // Each contact once, seen from its lower body (docs/formats.md); the other order is a
    // dump fix fdem/dump did not write (the pair of two lines would count twice).
    if (c.body_p > c.body_q)
      throw std::runtime_error(fmt::format("{}:{}: contact with body_p {} > body_q {} (body_p < body_q: each contact "
                                           "once, from its lower body)", contacts_path, contact_lines[k], c.body_p,
                                           c.body_q));
    for (std::int64_t id : {c.body_p, c.body_q})
      if (!line_of_body.count(id))
        throw std::runtime_error(fmt::format("{}:{}: body {} is not in {}", contacts_path, contact_lines[k], id, grains_path));
    if (std::abs(c.normal.norm() - 1.0) > 1e-6)
      throw std::runtime_error(fmt::format("{}:{}: normal ({}, {}) is not a unit vector", contacts_path, contact_lines[k],
                                           c.normal.x(), c.normal.y()));
  }
  std::vector<BodyRotation> bodies;
  bodies.reserve(grains.grains.size());
  for (const GrainRecord& g : grains.grains) bodies.push_back({g.id, g.rotation});
  ReducedStep r;
  r.cell = a;
  try {
    r.micro = compute_micromechanics(contacts.contacts, bodies, a.lx * a.ly, a.thickness);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{} and {}: {}", contacts_path, grains_path, e.what()));
  }
  r.contacts = std::move(contacts.contacts);
  return r;
}

std::vector<std::string> reduced_columns() {
  std::vector<std::string> cols = {"step", "lx", "ly", "sxx", "syy", "sxy"};
  const auto& micro = micromechanics_columns();
  cols.insert(cols.end(), micro.begin(), micro.end());
  return cols;
}

void append_reduced_row(std::string& csv, const ReducedStep& r) {
  const Eigen::Matrix2d& s = r.micro.stress;
  std::vector<double> values = {r.cell.lx, r.cell.ly, s(0, 0), s(1, 1), 0.5 * (s(0, 1) + s(1, 0))};
  for (double v : micromechanics_values(r.micro)) values.push_back(v);
  // Finite inputs can still overflow (values near 1e308 in a dump): an infinite result is
  // refused like a non-finite input, naming the step and the column (NaN stays: 0/0 of an
  // empty sample is "undefined", not an overflow).
  const std::vector<std::string> names = reduced_columns();
  for (std::size_t k = 0; k < values.size(); ++k)
    if (std::isinf(values[k]))
      throw std::runtime_error(fmt::format(
          "step {}: {} = {} overflows (the dump's values are too large to reduce; a diverged run?)",
          r.cell.step, k + 1 < names.size() ? names[k + 1] : "value", values[k]));
  csv += fmt::format("{}", r.cell.step);
  for (double v : values) csv += fmt::format(",{:.17g}", v);
  csv += '\n';
}

std::string per_grain_csv(const ReducedStep& r) {
  const Micromechanics& m = r.micro;
  std::string text = "id,n_contacts,b,b_bounded,rotation\n";
  for (std::size_t i = 0; i < m.body_ids.size(); ++i)
    text += fmt::format("{},{},{:.17g},{:.17g},{:.17g}\n", m.body_ids[i],
                        m.contacts.contacts_per_body[i], m.blocking.b[i],
                        m.blocking.b_bounded[i], m.body_rotation[i]);
  return text;
}

void write_per_grain_csv(const std::string& path, const ReducedStep& r) {
  const std::string text = per_grain_csv(r);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace fdem
