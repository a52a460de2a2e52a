// fdem_case merge-csv, merge-attempts, check-target: the curves of a case's attempts.
#include "postproc/study/case_commands.h"
#include "postproc/study/case_csv.h"
#include "postproc/study/case_timing.h"

#include <fmt/format.h>

#include <memory>
#include <string>
#include <vector>

namespace fdem::study::cli {

void add_curve_commands(CLI::App& app, int& status) {
  struct Opts {
    std::string out, case_dir;
    std::vector<std::string> parts;
    double target = 0;
  };
  auto o = std::make_shared<Opts>();

  auto* merge = app.add_subcommand("merge-csv", "merge the CSVs of a run's attempts (a resumed run repeats steps)");
  merge->add_option("--out", o->out, "merged CSV to write")->required();
  merge->add_option("parts", o->parts, "CSV files, in attempt order")->required()->check(CLI::ExistingFile);
  merge->callback([o] { merge_csv_files(o->parts, o->out); });

  auto* attempts = app.add_subcommand("merge-attempts", "CASE/run/shear.csv := the curve of every attempt");
  attempts->add_option("case_dir", o->case_dir, "case folder")->required()->check(CLI::ExistingDirectory);
  attempts->callback([o] { merge_case_attempts(o->case_dir); });

  auto* ct = app.add_subcommand("check-target", "print the final eps_a; exit 0 if it reached 0.999 target");
  ct->add_option("case_dir", o->case_dir, "case folder")->required()->check(CLI::ExistingDirectory);
  ct->add_option("--target", o->target, "eps_a to reach")->required();
  ct->callback([o, &status] {
    const auto eps = final_axial_strain(o->case_dir);
    fmt::print("{}\n", eps ? fmt::format("{}", *eps) : std::string("none"));
    status = reached_target(eps, o->target) ? 0 : 1;
  });
}

}  // namespace fdem::study::cli
