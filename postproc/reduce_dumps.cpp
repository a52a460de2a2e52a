#include "postproc/reduce_dumps.h"

#include "core/atomic_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <stdexcept>

namespace fdem {

namespace fs = std::filesystem;

std::vector<std::int64_t> dump_steps(const std::string& dir) {
  if (!fs::is_directory(dir))
    throw std::runtime_error("fdem_reduce: dump directory " + dir + " does not exist");
  const std::regex name(R"(contacts\.(\d+)\.csv)");
  std::vector<std::int64_t> steps;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::smatch match;
    const std::string file = entry.path().filename().string();
    if (!std::regex_match(file, match, name)) continue;
    const std::int64_t step = std::stoll(match[1].str());
    if (fs::exists(fs::path(dir) / grain_dump_name(step))) steps.push_back(step);
  }
  std::sort(steps.begin(), steps.end());
  return steps;
}

ReducedStep reduce_dump_step(const std::string& dir, std::int64_t step) {
  const std::string contacts_path = (fs::path(dir) / contact_dump_name(step)).string();
  const std::string grains_path = (fs::path(dir) / grain_dump_name(step)).string();
  ContactDump contacts = read_contact_dump(contacts_path);
  const GrainDump grains = read_grain_dump(grains_path);
  const CellHeader& a = contacts.cell;
  const CellHeader& b = grains.cell;
  if (a.step != b.step || a.lx != b.lx || a.ly != b.ly || a.thickness != b.thickness)
    throw std::runtime_error(fmt::format(
        "fdem_reduce: headers of {} (step {} lx {} ly {} t {}) and {} (step {} lx {} ly {} "
        "t {}) disagree", contacts_path, a.step, a.lx, a.ly, a.thickness, grains_path, b.step,
        b.lx, b.ly, b.thickness));
  std::vector<BodyRotation> bodies;
  bodies.reserve(grains.grains.size());
  for (const GrainRecord& g : grains.grains) bodies.push_back({g.id, g.rotation});
  ReducedStep r;
  r.cell = a;
  r.micro = compute_micromechanics(contacts.contacts, bodies, a.lx * a.ly, a.thickness);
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
  csv += fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", r.cell.step, r.cell.lx,
                     r.cell.ly, s(0, 0), s(1, 1), 0.5 * (s(0, 1) + s(1, 0)));
  for (double v : micromechanics_values(r.micro)) csv += fmt::format(",{:.17g}", v);
  csv += '\n';
}

void write_per_grain_csv(const std::string& path, const ReducedStep& r) {
  const Micromechanics& m = r.micro;
  std::string text = "id,n_contacts,b,b_bounded,rotation\n";
  for (std::size_t i = 0; i < m.body_ids.size(); ++i)
    text += fmt::format("{},{},{:.17g},{:.17g},{:.17g}\n", m.body_ids[i],
                        m.contacts.contacts_per_body[i], m.blocking.b[i],
                        m.blocking.b_bounded[i], m.body_rotation[i]);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace fdem
