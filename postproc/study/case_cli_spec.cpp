// fdem_case expand-cases, study-settings, paper-cases: the cases the runner runs, from a
// case list (input_scripts/studies/*.json) or the paper's list of its options.
#include "postproc/study/case_commands.h"
#include "postproc/study/paper_case_list.h"
#include "postproc/study/study_spec.h"

#include <fmt/format.h>

#include <memory>
#include <sstream>
#include <string>

namespace fdem::study::cli {

void add_spec_commands(CLI::App& app, int& /*status*/) {
  auto list = std::make_shared<std::string>();

  auto* expand = app.add_subcommand("expand-cases", "the case lines of a case list: NAME D3 SEED ROLE REF "
                                                    "FACTOR PACK VARS (input_scripts/studies/*.json)");
  expand->add_option("list", *list, "case list (JSON)")->required();
  expand->callback([list] {
    for (const CaseLine& c : expand_cases(read_study_spec(*list))) fmt::print("{}\n", format_case_line(c));
  });

  auto* settings = app.add_subcommand("study-settings", "the shared settings of a case list, KEY=VALUE lines");
  settings->add_option("list", *list, "case list (JSON)")->required();
  settings->callback([list] { fmt::print("{}", format_study_settings(read_study_spec(*list))); });

  struct Paper {
    std::string d3 = "0 0.02 0.06 0.12 0.18", scatter_d3 = "0.12", rate_d3 = "0.12";
    int seed = 1, seeds = 0;
    bool no_scatter = false, no_rate = false;
  };
  auto p = std::make_shared<Paper>();
  auto* paper = app.add_subcommand("paper-cases", "the case lines of the paper's study (paper_case_list.h), "
                                                  "as run_study.sh lists it without --cases");
  paper->add_option("--d3", p->d3, "D3 values of the main series (space separated)")->capture_default_str();
  paper->add_option("--seed", p->seed, "seed of the main series")->check(CLI::NonNegativeNumber)->capture_default_str();
  paper->add_option("--seeds", p->seeds, "ensemble of N seeds (0: one seed)")->check(CLI::NonNegativeNumber);
  paper->add_option("--scatter-d3", p->scatter_d3, "D3 of the second-seed case (one seed)")->capture_default_str();
  paper->add_flag("--no-scatter", p->no_scatter, "no second-seed case");
  paper->add_option("--rate-d3", p->rate_d3, "D3 of the slower case")->capture_default_str();
  paper->add_flag("--no-rate", p->no_rate, "no slower case");
  paper->callback([p] {
    PaperListOptions opt;
    opt.d3.clear();
    std::istringstream words(p->d3);
    for (std::string w; words >> w;) opt.d3.push_back(w);
    opt.seed = p->seed;
    if (p->seeds > 0) opt.seeds = p->seeds;
    opt.scatter_d3 = p->no_scatter ? std::nullopt : std::optional<std::string>(p->scatter_d3);
    opt.rate_d3 = p->no_rate ? std::nullopt : std::optional<std::string>(p->rate_d3);
    for (const CaseLine& c : expand_cases(paper_study_spec(opt))) fmt::print("{}\n", format_case_line(c));
  });
}

}  // namespace fdem::study::cli
