#include "postproc/study/study_spec.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace fdem::study {

namespace {

using nlohmann::json;

[[noreturn]] void refuse(const std::string& where, const std::string& what) {
  throw std::runtime_error(fmt::format("{}: {}", where, what));
}

// A case line is split into words by the runner: no value may hold a space or a comma.
void check_word(const std::string& where, const std::string& key, const std::string& value) {
  if (value.empty() || value.find_first_of(" ,\t\n") != std::string::npos)
    refuse(where, fmt::format("{} '{}': must be one word without spaces or commas", key, value));
}

// Shortest text that reads back as the same double ("0.12", "0", "6.7e-04" -> "0.00067").
std::string number_text(double v) { return fmt::format("{}", v); }

std::string positive_number(const json& j, const std::string& where, const std::string& key) {
  if (!j.is_number() || !std::isfinite(j.get<double>()) || j.get<double>() <= 0)
    refuse(where, fmt::format("{} {}: must be a positive number", key, j.dump()));
  return number_text(j.get<double>());
}

int whole(const json& j, const std::string& where, const std::string& key, int min) {
  if (!j.is_number_integer() || j.get<long long>() < min || j.get<long long>() > 1000000000)
    refuse(where, fmt::format("{} {}: must be a whole number >= {}", key, j.dump(), min));
  return j.get<int>();
}

void only_keys(const json& j, const std::string& where, const std::set<std::string>& allowed) {
  for (const auto& [key, value] : j.items())
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      refuse(where, fmt::format("unknown key \"{}\" (known: {})", key, list));
    }
}

CaseTemplate read_case(const json& c, const std::string& where) {
  if (!c.is_object()) refuse(where, "must be an object");
  only_keys(c, where, {"name", "d3", "pack", "vars", "role", "reference", "rate_factor", "seed"});
  CaseTemplate t;
  if (!c.contains("name") || !c["name"].is_string()) refuse(where, "needs a \"name\" (a string)");
  t.name = c["name"].get<std::string>();
  static const std::regex name_re("[A-Za-z0-9._-]+");
  if (!std::regex_match(t.name, name_re))
    refuse(where, fmt::format("name '{}': letters, digits, '.', '_' and '-' only", t.name));
  const std::string at = fmt::format("{} \"{}\"", where, t.name);
  if (!c.contains("d3") || !c["d3"].is_number() || !std::isfinite(c["d3"].get<double>()) ||
      c["d3"].get<double>() < 0)
    refuse(at, fmt::format("d3 {}: needs a number >= 0", c.contains("d3") ? c["d3"].dump() : "missing"));
  t.d3 = number_text(c["d3"].get<double>());
  if (c.contains("pack")) {
    if (!c["pack"].is_array()) refuse(at, "pack: must be a list of fourier_gen pack options");
    for (const json& a : c["pack"]) {
      if (!a.is_string() && !a.is_number()) refuse(at, fmt::format("pack option {}: not a word", a.dump()));
      const std::string w = a.is_string() ? a.get<std::string>() : number_text(a.get<double>());
      check_word(at, "pack option", w);
      for (const char* own : {"--n", "--seed", "--out", "--d3"})
        if (w == own || w.rfind(std::string(own) + "=", 0) == 0)
          refuse(at, fmt::format("pack option {}: set by the runner for every case (give \"d3\", the "
                                 "study's \"grains\" and \"seeds\")", w));
      t.pack.push_back(w);
    }
  }
  if (c.contains("vars")) {
    if (!c["vars"].is_object()) refuse(at, "vars: must be an object of in.biaxial settings");
    for (const auto& [k, v] : c["vars"].items()) {
      for (const char* own : {"target_strain", "strain_rate", "dump_every", "scripts", "packing", "out", "resume"})
        if (k == own) refuse(at, fmt::format("vars {}: set by the runner (the study's target_strain, rate "
                                             "and dumps)", k));
      if (!v.is_string() && !v.is_number()) refuse(at, fmt::format("vars {} {}: not a word", k, v.dump()));
      const std::string value = v.is_string() ? v.get<std::string>() : number_text(v.get<double>());
      check_word(at, "vars " + k, value);
      check_word(at, "vars name", k);
      t.vars.emplace_back(k, value);
    }
  }
  if (c.contains("rate_factor")) t.rate_factor = positive_number(c["rate_factor"], at, "rate_factor");
  if (c.contains("reference")) {
    if (!c["reference"].is_string()) refuse(at, "reference: must be a case name");
    t.reference = c["reference"].get<std::string>();
    t.role = t.rate_factor == "1" ? "scatter" : "rate";
  }
  if (c.contains("role")) {
    if (!c["role"].is_string()) refuse(at, "role: must be main, scatter or rate");
    t.role = c["role"].get<std::string>();
    if (t.role != "main" && t.role != "scatter" && t.role != "rate")
      refuse(at, fmt::format("role '{}': must be main, scatter or rate", t.role));
  }
  if (t.role == "rate" && t.reference.empty()) refuse(at, "role rate: needs the \"reference\" case it repeats");
  if (t.role != "rate" && t.rate_factor != "1")
    refuse(at, fmt::format("rate_factor {}: only a rate case (with a \"reference\") runs at another rate",
                           t.rate_factor));
  if (c.contains("seed")) t.seed = whole(c["seed"], at, "seed", 0);
  return t;
}

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : ",") + w;
  return s.empty() ? "-" : s;
}

}  // namespace

StudySpec read_study_spec(const std::string& path) {
  std::ifstream in(path);
  if (!in) refuse(path, "cannot open the case list");
  std::stringstream text;
  text << in.rdbuf();
  json j;
  try {
    j = json::parse(text.str());
  } catch (const json::parse_error& e) {
    refuse(path, fmt::format("not JSON: {}", e.what()));
  }
  if (!j.is_object()) refuse(path, "must be a JSON object");
  only_keys(j, path, {"study", "description", "grains", "seed", "seeds", "target_strain", "cases", "compare"});
  StudySpec s;
  if (!j.contains("study") || !j["study"].is_string()) refuse(path, "needs a \"study\" name (a string)");
  s.study = j["study"].get<std::string>();
  check_word(path, "study", s.study);
  if (!j.contains("grains")) refuse(path, "needs \"grains\" (grains per packing)");
  s.grains = whole(j["grains"], path, "grains", 1);
  if (j.contains("seed")) s.seed = whole(j["seed"], path, "seed", 0);
  if (j.contains("seeds")) s.seeds = whole(j["seeds"], path, "seeds", 1);
  if (!j.contains("target_strain")) refuse(path, "needs \"target_strain\" (eps_a to reach)");
  s.target_strain = positive_number(j["target_strain"], path, "target_strain");
  if (!j.contains("cases") || !j["cases"].is_array() || j["cases"].empty())
    refuse(path, "needs \"cases\", a non-empty list");
  std::set<std::string> names;
  for (std::size_t k = 0; k < j["cases"].size(); ++k) {
    CaseTemplate t = read_case(j["cases"][k], fmt::format("{}: cases[{}]", path, k));
    if (!names.insert(t.name).second) refuse(path, fmt::format("cases[{}]: name '{}' given twice", k, t.name));
    if (s.seeds && t.seed)
      refuse(path, fmt::format("cases[{}] \"{}\": a \"seed\" of its own in an ensemble (\"seeds\" {})", k,
                               t.name, *s.seeds));
    s.cases.push_back(std::move(t));
  }
  for (std::size_t k = 0; k < s.cases.size(); ++k) {
    const CaseTemplate& t = s.cases[k];
    if (t.reference.empty()) continue;
    const auto ref = std::find_if(s.cases.begin(), s.cases.end(), [&](const CaseTemplate& o) { return o.name == t.reference; });
    if (ref == s.cases.end())
      refuse(path, fmt::format("cases[{}] \"{}\": reference '{}' is no case of the list", k, t.name, t.reference));
    if (!ref->reference.empty())
      refuse(path, fmt::format("cases[{}] \"{}\": reference '{}' repeats another case itself", k, t.name,
                               t.reference));
    // It shears its reference's sample: the same packing.
    if (ref->d3 != t.d3 || ref->pack != t.pack)
      refuse(path, fmt::format("cases[{}] \"{}\": d3 and pack must be those of its reference '{}', whose "
                               "sample it shears", k, t.name, t.reference));
  }
  if (j.contains("compare")) {
    if (!j["compare"].is_array()) refuse(path, "compare: must be a list of [case, against] pairs");
    for (std::size_t k = 0; k < j["compare"].size(); ++k) {
      const json& pair = j["compare"][k];
      if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string())
        refuse(path, fmt::format("compare[{}] {}: must be a pair of case names", k, pair.dump()));
      for (const json& name : pair)
        if (!names.count(name.get<std::string>()))
          refuse(path, fmt::format("compare[{}]: '{}' is no case of the list", k, name.get<std::string>()));
      s.compare.emplace_back(pair[0].get<std::string>(), pair[1].get<std::string>());
    }
  }
  return s;
}

std::vector<CaseLine> expand_cases(const StudySpec& spec) {
  std::vector<CaseLine> out;
  const auto line = [](const CaseTemplate& t, std::string name, int seed, std::string ref) {
    return CaseLine{std::move(name), t.d3, seed, t.role, std::move(ref), t.rate_factor, t.pack, t.vars};
  };
  if (!spec.seeds) {
    for (const CaseTemplate& t : spec.cases) out.push_back(line(t, t.name, t.seed.value_or(spec.seed), t.reference));
    return out;
  }
  for (const bool repeats : {false, true})
    for (int s = spec.seed; s < spec.seed + *spec.seeds; ++s)
      for (const CaseTemplate& t : spec.cases)
        if (t.reference.empty() != repeats)
          out.push_back(line(t, fmt::format("{}_s{}", t.name, s), s,
                             repeats ? fmt::format("{}_s{}", t.reference, s) : std::string()));
  return out;
}

std::string format_case_line(const CaseLine& c) {
  std::vector<std::string> vars;
  for (const auto& [k, v] : c.vars) vars.push_back(k + "=" + v);
  return fmt::format("{} {} {} {} {} {} {} {}", c.name, c.d3, c.seed, c.role, c.reference.empty() ? "-" : c.reference,
                     c.rate_factor, joined(c.pack), joined(vars));
}

std::string format_study_settings(const StudySpec& spec) {
  return fmt::format("STUDY_NAME={}\nN_GRAINS={}\nSEED={}\nSEEDS={}\nTARGET={}\n", spec.study, spec.grains,
                     spec.seed, spec.seeds ? std::to_string(*spec.seeds) : std::string(), spec.target_strain);
}

std::string pack_words(const CaseLine& c) {
  std::string out;
  for (const auto& w : c.pack) out += (out.empty() ? "" : " ") + w;
  return out;
}

std::string vars_words(const CaseLine& c) {
  std::string out;
  for (const auto& [name, value] : c.vars) out += (out.empty() ? "" : " ") + name + "=" + value;
  return out;
}

}  // namespace fdem::study
