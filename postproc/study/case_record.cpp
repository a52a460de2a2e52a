#include "postproc/study/case_record.h"

#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "postproc/study/solver_log.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fdem::study {
namespace fs = std::filesystem;
namespace {

bool is_json_number(const std::string& s) {
  static const std::regex re(R"(-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?)");
  return std::regex_match(s, re);
}

bool is_json_integer(const std::string& s) {
  static const std::regex re(R"(-?(0|[1-9][0-9]*))");
  return std::regex_match(s, re);
}

std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }


// --- timing.env ---------------------------------------------------------------------

long long parse_integer(const std::string& v, const std::string& where) {
  if (!is_json_integer(v) || v.size() > 18)
    throw std::runtime_error(fmt::format("{}: '{}' is not an integer", where, v));
  return std::stoll(v);
}

// --- case.json: a flat view of the JSON keeping each number's text -----------------

struct Scalar {
  char kind = 0;  // 's' string, 'n' number, 'b' boolean, 'z' null, 'o' object, 'a' array, 'x' binary
  std::string text;
};

// SAX handler: every value under its path ("/stages/pack/wall_s"), numbers as written.
class FlatSax : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::map<std::string, Scalar> values;
  std::string error;

  bool null() override { return put('z', "null"); }
  bool boolean(bool b) override { return put('b', b ? "true" : "false"); }
  bool number_integer(number_integer_t v) override { return put('n', std::to_string(v)); }
  bool number_unsigned(number_unsigned_t v) override { return put('n', std::to_string(v)); }
  bool number_float(number_float_t, const string_t& s) override { return put('n', s); }
  bool string(string_t& s) override { return put('s', s); }
  bool binary(binary_t&) override { return put('x', ""); }
  bool start_object(std::size_t) override { return open('o', false); }
  bool key(string_t& k) override {
    key_ = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open('a', true); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    error = e.what();
    return false;
  }

 private:
  struct Open {
    std::string path;
    bool array;
    long index;
  };
  std::vector<Open> open_;
  std::string key_;

  std::string value_path() {
    if (open_.empty()) return "";
    Open& o = open_.back();
    return o.path + "/" + (o.array ? std::to_string(o.index++) : key_);
  }
  bool put(char kind, std::string text) {
    values[value_path()] = {kind, std::move(text)};
    return true;
  }
  bool open(char kind, bool array) {
    const std::string p = value_path();
    values[p] = {kind, ""};
    open_.push_back({p, array, 0});
    return true;
  }
  bool close() {
    open_.pop_back();
    return true;
  }
};

class CaseJsonView {
 public:
  CaseJsonView(const std::string& text, const std::string& path) : path_(path) {
    FlatSax sax;
    if (!nlohmann::json::sax_parse(text, &sax))
      throw std::runtime_error(fmt::format("{}: {}", path, sax.error));
    values_ = std::move(sax.values);
    if (values_[""].kind != 'o') throw std::runtime_error(fmt::format("{}: not a JSON object", path));
  }
  const Scalar& at(const std::string& key, char kind) const {
    const auto it = values_.find("/" + key);
    if (it == values_.end()) throw std::runtime_error(fmt::format("{}: no key '{}'", path_, key));
    if (it->second.kind != kind)
      throw std::runtime_error(fmt::format("{}: '{}' is not {}", path_, key,
                                           kind == 's' ? "a string" : kind == 'n' ? "a number" : "an object"));
    return it->second;
  }
  std::string str(const std::string& key) const { return at(key, 's').text; }
  bool has(const std::string& key) const { return values_.count("/" + key) > 0; }
  JsonNumber number(const std::string& key) const {
    try {
      return JsonNumber::parse(at(key, 'n').text, key);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(fmt::format("{}: {}", path_, e.what()));
    }
  }
  long long integer(const std::string& key) const {
    return parse_integer(at(key, 'n').text, fmt::format("{}: '{}'", path_, key));
  }

 private:
  std::string path_;
  std::map<std::string, Scalar> values_;
};

bool near(double x, double y) { return std::fabs(x - y) <= 1e-5 * std::fabs(y) + 1e-12; }

}  // namespace

// --- JsonNumber -----------------------------------------------------------------------

JsonNumber JsonNumber::parse(const std::string& text, const std::string& what) {
  if (!is_json_number(text))
    throw std::invalid_argument(fmt::format("{}: '{}' is not a number (JSON number syntax)", what, text));
  JsonNumber n;
  n.text_ = text;
  n.value_ = std::strtod(text.c_str(), nullptr);
  if (!std::isfinite(n.value_))
    throw std::invalid_argument(fmt::format("{}: '{}' is out of range", what, text));
  return n;
}

JsonNumber JsonNumber::fixed3(double value) {
  if (!std::isfinite(value)) throw std::invalid_argument(fmt::format("not a finite number: {}", value));
  std::string t = fmt::format("{:.3f}", value);
  if (t == "-0.000") t = "0.000";
  return parse(t, "fixed3");
}

// --- timing.env -----------------------------------------------------------------------

std::string format_timing(const CaseTiming& t) {
  std::string out = fmt::format(
      "pack_s={}\nconsolidate_s={}\nshear_s={}\nconsolidate_steps={}\nshear_steps={}\nattempts={}\n",
      t.pack_s.text(), t.consolidate_s.text(), t.shear_s.text(), t.consolidate_steps, t.shear_steps,
      t.attempts);
  if (t.solver_start)
    out += fmt::format("solver_start={:.6f}\nsolver_consolidate_s0={}\nsolver_shear_s0={}\n", *t.solver_start,
                       t.solver_consolidate_s0.text(), t.solver_shear_s0.text());
  return out;
}

CaseTiming read_timing(const std::string& case_dir) {
  const std::string path = (fs::path(case_dir) / "timing.env").string();
  CaseTiming t;
  if (!fs::exists(path)) return t;
  std::istringstream in(read_text_file(path));
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = fmt::format("{}:{}", path, line_no);
    const auto eq = line.find('=');
    if (eq == std::string::npos) throw std::runtime_error(fmt::format("{}: '{}' is not key=value", where, line));
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    try {
      if (key == "pack_s") t.pack_s = JsonNumber::parse(value, key);
      else if (key == "consolidate_s") t.consolidate_s = JsonNumber::parse(value, key);
      else if (key == "shear_s") t.shear_s = JsonNumber::parse(value, key);
      else if (key == "consolidate_steps") t.consolidate_steps = parse_integer(value, key);
      else if (key == "shear_steps") t.shear_steps = parse_integer(value, key);
      else if (key == "attempts") t.attempts = static_cast<int>(parse_integer(value, key));
      else if (key == "solver_start") t.solver_start = JsonNumber::parse(value, key).value();
      else if (key == "solver_consolidate_s0") t.solver_consolidate_s0 = JsonNumber::parse(value, key);
      else if (key == "solver_shear_s0") t.solver_shear_s0 = JsonNumber::parse(value, key);
      else throw std::runtime_error(fmt::format("unknown key '{}'", key));
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("{}: {}", where, e.what()));
    }
  }
  return t;
}

void write_timing(const std::string& case_dir, const CaseTiming& t) {
  const std::string text = format_timing(t);
  write_file_atomically((fs::path(case_dir) / "timing.env").string(), [&](std::ostream& os) { os << text; });
}

// --- case.json ------------------------------------------------------------------------

std::string format_case_json(const CaseRecord& r) {
  const CaseTiming& t = r.timing;
  return fmt::format(
      "{{\n"
      "  \"name\": {}, \"d3\": {}, \"seed\": {}, \"role\": {}, \"reference\": {},\n"
      "  \"n_grains\": {}, \"ranks\": {}, \"strain_rate\": {}, \"rate_factor\": {},\n"
      "  \"target_strain\": {}, \"inertial_target\": {}, \"status\": {},\n"
      "  {}{}{}\"attempts\": {},\n"
      "  \"stages\": {{\n"
      "    \"pack\": {{\"wall_s\": {}, \"steps\": 0}},\n"
      "    \"consolidate\": {{\"wall_s\": {}, \"steps\": {}}},\n"
      "    \"shear\": {{\"wall_s\": {}, \"steps\": {}}}\n"
      "  }}\n"
      "}}\n",
      quoted(r.name), r.d3.text(), r.seed, quoted(r.role), quoted(r.reference), r.n_grains, r.ranks,
      r.strain_rate.text(), r.rate_factor.text(), r.target_strain.text(), r.inertial_target.text(),
      quoted(r.status),
      r.integrator.empty() ? std::string() : fmt::format("\"integrator\": {}, ", quoted(r.integrator)),
      r.dt_safety ? fmt::format("\"dt_safety\": {}, ", r.dt_safety->text()) : std::string(),
      (r.pack.empty() ? std::string() : fmt::format("\"pack\": {}, ", quoted(r.pack))) +
          (r.vars.empty() ? std::string() : fmt::format("\"vars\": {}, ", quoted(r.vars))),
      t.attempts, t.pack_s.text(), t.consolidate_s.text(), t.consolidate_steps,
      t.shear_s.text(), t.shear_steps);
}

CaseRecord parse_case_json(const std::string& text, const std::string& path) {
  const CaseJsonView j(text, path);
  CaseRecord r;
  r.name = j.str("name");
  r.d3 = j.number("d3");
  r.seed = static_cast<int>(j.integer("seed"));
  r.role = j.str("role");
  r.reference = j.str("reference");
  r.n_grains = static_cast<int>(j.integer("n_grains"));
  r.ranks = static_cast<int>(j.integer("ranks"));
  r.strain_rate = j.number("strain_rate");
  r.rate_factor = j.number("rate_factor");
  r.target_strain = j.number("target_strain");
  r.inertial_target = j.number("inertial_target");
  r.status = j.str("status");
  if (j.has("integrator")) r.integrator = j.str("integrator");
  if (j.has("dt_safety")) r.dt_safety = j.number("dt_safety");
  if (j.has("pack")) r.pack = j.str("pack");
  if (j.has("vars")) r.vars = j.str("vars");
  r.timing.attempts = static_cast<int>(j.integer("attempts"));
  j.at("stages", 'o');
  r.timing.pack_s = j.number("stages/pack/wall_s");
  r.timing.consolidate_s = j.number("stages/consolidate/wall_s");
  r.timing.consolidate_steps = j.integer("stages/consolidate/steps");
  r.timing.shear_s = j.number("stages/shear/wall_s");
  r.timing.shear_steps = j.integer("stages/shear/steps");
  return r;
}

CaseRecord read_case_json(const std::string& path) { return parse_case_json(read_text_file(path), path); }

void write_case_json(const std::string& case_dir, const CaseRecord& r) {
  if (r.name.empty()) throw std::invalid_argument("case.json: empty case name");
  if (r.status.empty()) throw std::invalid_argument("case.json: empty status");
  if (r.role != "main" && r.role != "scatter" && r.role != "rate")
    throw std::invalid_argument(fmt::format("case.json: role '{}' is not one of main, scatter, rate", r.role));
  if (r.seed < 0) throw std::invalid_argument(fmt::format("case.json: seed {} is negative", r.seed));
  if (r.n_grains < 1) throw std::invalid_argument(fmt::format("case.json: n_grains {} is below 1", r.n_grains));
  if (r.ranks < 1) throw std::invalid_argument(fmt::format("case.json: ranks {} is below 1", r.ranks));
  if (r.timing.attempts < 0)
    throw std::invalid_argument(fmt::format("case.json: attempts {} is negative", r.timing.attempts));
  const std::string text = format_case_json(r);
  write_file_atomically((fs::path(case_dir) / "case.json").string(), [&](std::ostream& os) { os << text; });
}

bool is_same_finished_case(const std::string& case_dir, const CaseIdentity& want, std::string* why) {
  auto no = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  const fs::path dir(case_dir);
  if (!fs::exists(dir / "DONE")) return no(fmt::format("{}: not finished (no DONE)", case_dir));
  if (!fs::exists(dir / "case.json")) return no(fmt::format("{}: no case.json", case_dir));
  const std::string path = (dir / "case.json").string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("{}: {}", path, e.what()));
  }
  auto num = [&](const char* key, double& v) {
    if (!j.is_object() || !j.contains(key) || !j.at(key).is_number()) return false;
    v = j.at(key).get<double>();
    return true;
  };
  double d3, seed, n, target, factor, rate;
  if (!num("d3", d3) || !num("seed", seed) || !num("n_grains", n) || !num("target_strain", target) ||
      !num("rate_factor", factor) || !num("strain_rate", rate))
    return no(fmt::format("{}: lacks one of d3, seed, n_grains, target_strain, rate_factor, strain_rate", path));
  if (!near(d3, want.d3)) return no(fmt::format("d3 {} != {}", d3, want.d3));
  if (seed != want.seed) return no(fmt::format("seed {} != {}", seed, want.seed));
  if (n != want.n_grains) return no(fmt::format("n_grains {} != {}", n, want.n_grains));
  if (!near(target, want.target_strain))
    return no(fmt::format("target_strain {} != {}", target, want.target_strain));
  if (!near(factor, want.rate_factor)) return no(fmt::format("rate_factor {} != {}", factor, want.rate_factor));
  if (!near(rate, want.strain_rate)) return no(fmt::format("strain_rate {} != {}", rate, want.strain_rate));
  if (want.dt_safety) {
    double dt_safety = kDtSafetyBeforeRecorded;
    if (j.contains("dt_safety") && !num("dt_safety", dt_safety))
      return no(fmt::format("{}: dt_safety is not a number", path));
    if (!near(dt_safety, *want.dt_safety))
      return no(fmt::format("dt_safety {} != {}", dt_safety, *want.dt_safety));
  }
  const auto text = [&](const char* key) {
    return j.contains(key) && j.at(key).is_string() ? j.at(key).get<std::string>() : std::string();
  };
  if (text("pack") != want.pack) return no(fmt::format("pack '{}' != '{}'", text("pack"), want.pack));
  if (text("vars") != want.vars) return no(fmt::format("vars '{}' != '{}'", text("vars"), want.vars));
  if (why) why->clear();
  return true;
}

namespace {

int parse_count(const std::string& text, const std::string& what, int min) {
  static const std::regex re("(0|[1-9][0-9]{0,8})");
  if (!std::regex_match(text, re) || std::stoi(text) < min)
    throw std::invalid_argument(fmt::format("{}: '{}' is not an integer >= {}", what, text, min));
  return std::stoi(text);
}

}  // namespace

CaseRecord case_record_from_text(const CaseRecordText& t) {
  CaseRecord r;
  r.name = t.name;
  r.d3 = JsonNumber::parse(t.d3, "--d3");
  r.seed = parse_count(t.seed, "--seed", 0);
  r.role = t.role;
  r.reference = t.reference == "-" ? "" : t.reference;
  r.n_grains = parse_count(t.n_grains, "--n-grains", 1);
  r.ranks = parse_count(t.ranks, "--ranks", 1);
  r.strain_rate = JsonNumber::parse(t.strain_rate, "--strain-rate");
  r.rate_factor = JsonNumber::parse(t.rate_factor, "--rate-factor");
  r.target_strain = JsonNumber::parse(t.target_strain, "--target-strain");
  r.inertial_target = JsonNumber::parse(t.inertial_target, "--inertial-target");
  r.status = t.status;
  r.timing = read_timing(t.case_dir);
  r.integrator = case_integrator(t.case_dir);
  if (!t.dt_safety.empty()) r.dt_safety = JsonNumber::parse(t.dt_safety, "--dt-safety");
  r.pack = t.pack;
  r.vars = t.vars;
  return r;
}

}  // namespace fdem::study
