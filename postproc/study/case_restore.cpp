#include "postproc/study/case_restore.h"

#include "postproc/study/case_attempt.h"
#include "postproc/study/case_publish.h"
#include "postproc/study/case_record.h"
#include "postproc/study/packing_identity.h"
#include "postproc/study/runner_output.h"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>

namespace fdem::study {
namespace fs = std::filesystem;

bool restore_committed_case(const StudyPlan& p, const PlannedCase& c) {
  const std::string& name = c.line.name;
  const std::string src = p.results + "/" + name, dir = p.options.study + "/" + name,
                    tmp = p.options.study + "/." + name + ".restoring";
  if (fs::exists(dir) || !fs::exists(src + "/case.json") || !fs::exists(src + "/shear.csv")) return true;
  fs::remove_all(tmp);
  copy_committed_case(src, tmp);
  CaseIdentity want;
  want.d3 = std::strtod(c.line.d3.c_str(), nullptr);
  want.seed = c.line.seed;
  want.n_grains = std::stoi(p.options.n_grains);
  want.target_strain = std::strtod(p.options.target.c_str(), nullptr);
  want.rate_factor = std::strtod(c.line.rate_factor.c_str(), nullptr);
  want.strain_rate = std::strtod(c.strain_rate.c_str(), nullptr);
  want.dt_safety = std::strtod(p.dt_safety.c_str(), nullptr);
  want.pack = pack_words(c.line);
  want.vars = vars_words(c.line);
  bool same = false;
  try {
    same = is_same_finished_case(tmp, want);
  } catch (const std::exception& e) {  // no answer: the runner stops on it
    warn(fmt::format("fdem_case same-case: {}", e.what()));
    fs::remove_all(tmp);
    return false;
  }
  if (!same) {
    fs::remove_all(tmp);
    return true;
  }
  say(fmt::format("[{}] restoring the finished case from {} (packing regenerated: n={} d3={} seed={})", name, src,
                  p.options.n_grains, c.line.d3, c.line.seed));
  if (pack_case(p, c.line, tmp + "/packing", tmp + "/pack.log") != 0) {
    warn(fmt::format("[{}] fourier_gen pack failed, see {}/pack.log", name, tmp));
    return false;
  }
  if (const auto d = packing_file_difference(src + "/packing.json", tmp + "/packing/packing.json")) {
    warn(fmt::format("{}/packing.json and {}/packing/packing.json differ at {}", src, tmp, *d));
    warn(fmt::format("[{}] not restored: the packing regenerated from seed {} is not the one the committed case "
                     "sheared (the generator changed?); run the case again after removing {}",
                     name, c.line.seed, src));
    fs::remove_all(tmp);
    return false;
  }
  fs::rename(tmp, dir);
  return true;
}

}  // namespace fdem::study
