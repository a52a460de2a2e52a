#include "postproc/study/study_case.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <limits>
#include <stdexcept>
#include <tuple>

namespace fdem::study {
namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("cannot open {}", path));
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: {}", path, e.what()));
  }
}

// The first "YYYY-MM-DDTHH:MM:SSZ" (date -u +%FT%TZ, as the runner writes it) of the
// file's first line, s since the epoch.
std::optional<double> utc_stamp_of_first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) return std::nullopt;
  std::tm tm{};
  std::istringstream ss(line);
  ss >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%SZ");
  if (ss.fail()) return std::nullopt;
  return static_cast<double>(timegm(&tm));
}

CaseRole parse_role(const std::string& s, const std::string& path) {
  if (s == "main") return CaseRole::main;
  if (s == "scatter") return CaseRole::scatter;
  if (s == "rate") return CaseRole::rate;
  throw std::runtime_error(
      fmt::format("{}: role '{}' is not one of main, scatter, rate", path, s));
}

}  // namespace

const char* role_name(CaseRole r) {
  switch (r) {
    case CaseRole::main: return "main";
    case CaseRole::scatter: return "scatter";
    case CaseRole::rate: return "rate";
  }
  return "?";
}

double initial_solid_fraction(const std::string& case_dir) {
  const fs::path cons = fs::path(case_dir) / "run" / "consolidation.csv";
  if (!fs::exists(cons)) return kNaN;
  const CsvColumns c = read_csv_columns(cons.string());
  if (c.rows() == 0) return kNaN;
  if (c.has("solid_fraction")) return c.col("solid_fraction").back();
  // eps_v = 1 − A/A0 with A0 the packing's box (fix fdem/biaxial's reference).
  const fs::path pack = fs::path(case_dir) / "packing";
  if (!c.has("eps_v") || !fs::exists(pack / "packing.json") || !fs::exists(pack / "grains.csv"))
    return kNaN;
  const nlohmann::json meta = read_json((pack / "packing.json").string());
  if (!meta.contains("Lx") || !meta.contains("Ly")) return kNaN;
  const double box0 = meta.at("Lx").get<double>() * meta.at("Ly").get<double>();
  const CsvColumns grains = read_csv_columns((pack / "grains.csv").string());
  double area = 0;
  for (double a : grains.col("area")) area += a;
  return area / (box0 * (1.0 - c.col("eps_v").back()));
}

StudyCase load_study_case(const std::string& dir, const MetricOptions& opt) {
  const std::string json_path = (fs::path(dir) / "case.json").string();
  const nlohmann::json j = read_json(json_path);
  StudyCase c;
  c.dir = dir;
  try {
    c.name = j.at("name").get<std::string>();
    c.d3 = j.at("d3").get<double>();
    c.seed = j.at("seed").get<int>();
    c.n_grains = j.value("n_grains", 0);
    c.ranks = j.value("ranks", 0);
    c.integrator = j.value("integrator", std::string());
    c.role = parse_role(j.value("role", std::string("main")), json_path);
    c.reference = j.value("reference", std::string());
    c.strain_rate = j.value("strain_rate", kNaN);
    c.rate_factor = j.value("rate_factor", 1.0);
    c.target_strain = j.value("target_strain", kNaN);
    if (j.contains("stages"))
      for (const auto& [stage, t] : j.at("stages").items())
        c.stages[stage] = {t.value("wall_s", 0.0), t.value("steps", 0LL)};
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("{}: {}", json_path, e.what()));
  }
  c.done = fs::exists(fs::path(dir) / "DONE");
  if (c.done) c.finished_s = utc_stamp_of_first_line(fs::path(dir) / "DONE");
  if (const auto first_attempt = utc_stamp_of_first_line(fs::path(dir) / "attempts.log")) {
    const auto pack = c.stages.find("pack");
    c.started_s = *first_attempt - (pack == c.stages.end() ? 0.0 : pack->second.wall_s);
  }
  c.shear = read_csv_columns((fs::path(dir) / "run" / "shear.csv").string());
  if (c.shear.rows() == 0)
    throw std::runtime_error(fmt::format("{}: no data rows", c.shear.path));
  c.metrics = compute_case_metrics(c.shear, initial_solid_fraction(dir), opt);
  // A case run before shear.csv had the bond order (results/study_2000_run1): the
  // consolidated state's row, recomputed from its restart file when it was run.
  const fs::path micro = fs::path(dir) / "consolidated_micro.csv";
  if (std::isnan(c.metrics.psi6_local_initial) && fs::exists(micro)) {
    const CsvColumns m = read_csv_columns(micro.string());
    if (m.rows() > 0 && m.has("psi6_local") && m.has("psi6_global")) {
      c.metrics.psi6_local_initial = m.col("psi6_local").front();
      c.metrics.psi6_global_initial = m.col("psi6_global").front();
    }
  }
  return c;
}

std::vector<StudyCase> load_study(const std::string& study_dir, const MetricOptions& opt) {
  if (!fs::is_directory(study_dir))
    throw std::runtime_error(fmt::format("study folder {} does not exist", study_dir));
  std::vector<std::string> dirs;
  for (const auto& e : fs::directory_iterator(study_dir))
    if (e.is_directory() && fs::exists(e.path() / "case.json") &&
        fs::exists(e.path() / "run" / "shear.csv"))
      dirs.push_back(e.path().string());
  std::vector<StudyCase> cases;
  for (const auto& d : dirs) cases.push_back(load_study_case(d, opt));
  std::sort(cases.begin(), cases.end(), [](const StudyCase& a, const StudyCase& b) {
    return std::tie(a.role, a.d3, a.name) < std::tie(b.role, b.d3, b.name);
  });
  return cases;
}

}  // namespace fdem::study
