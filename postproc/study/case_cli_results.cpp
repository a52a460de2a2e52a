// fdem_case publish, copy-committed: a finished case to the committed results and back
// (case_publish.h).
#include "postproc/study/case_commands.h"
#include "postproc/study/case_publish.h"

#include <memory>
#include <string>

namespace fdem::study::cli {

void add_results_commands(CLI::App& app, int& /*status*/) {
  struct Opts {
    std::string from, to;
  };
  auto o = std::make_shared<Opts>();

  auto* pub = app.add_subcommand("publish", "copy a finished case's small files to RESULTS/NAME, replacing it whole");
  pub->add_option("case_dir", o->from, "case folder")->required()->check(CLI::ExistingDirectory);
  pub->add_option("--to", o->to, "RESULTS/NAME")->required();
  pub->callback([o] { publish_case(o->from, o->to); });

  auto* cc = app.add_subcommand("copy-committed", "copy a committed case (RESULTS/NAME) into a new case folder");
  cc->add_option("committed", o->from, "RESULTS/NAME")->required()->check(CLI::ExistingDirectory);
  cc->add_option("--into", o->to, "the case folder to fill")->required();
  cc->callback([o] { copy_committed_case(o->from, o->to); });
}

}  // namespace fdem::study::cli
