// fdem_case write-case-json, same-case, same-packing: a case's record (case.json) and
// whether a case folder or a regenerated packing is the run the study wants.
#include "postproc/study/case_commands.h"
#include "postproc/study/case_record.h"
#include "postproc/study/packing_identity.h"

#include <fmt/format.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace fdem::study::cli {
void add_record_commands(CLI::App& app, int& status) {
  auto t = std::make_shared<CaseRecordText>();
  auto* wcj = app.add_subcommand("write-case-json", "write CASE/case.json (timings from CASE/timing.env, the "
                                                   "integrator from the solver's attempt logs)");
  wcj->add_option("case_dir", t->case_dir, "case folder")->required()->check(CLI::ExistingDirectory);
  wcj->add_option("--name", t->name, "case name")->required();
  wcj->add_option("--d3", t->d3, "D3 of the packing")->required();
  wcj->add_option("--seed", t->seed, "packing seed")->required();
  wcj->add_option("--role", t->role, "main | scatter | rate")->capture_default_str();
  wcj->add_option("--reference", t->reference, "case a scatter or rate case repeats ('-' or empty: none)");
  wcj->add_option("--n-grains", t->n_grains, "grains of the packing")->required();
  wcj->add_option("--ranks", t->ranks, "MPI ranks")->required();
  wcj->add_option("--strain-rate", t->strain_rate, "strain rate (1/s)")->required();
  wcj->add_option("--rate-factor", t->rate_factor, "factor on the study's rate")->required();
  wcj->add_option("--target-strain", t->target_strain, "eps_a to reach")->required();
  wcj->add_option("--inertial-target", t->inertial_target, "inertial number the rate was chosen for")->required();
  wcj->add_option("--status", t->status, "running | done")->required();
  wcj->add_option("--dt-safety", t->dt_safety, "time step over the critical step the solver was given");
  wcj->add_option("--pack", t->pack, "extra fourier_gen pack options of a case-list case (space separated)");
  wcj->add_option("--vars", t->vars, "in.biaxial settings of a case-list case (NAME=VALUE, space separated)");
  wcj->callback([t] { write_case_json(t->case_dir, case_record_from_text(*t)); });

  struct Same {
    std::string case_dir;
    CaseIdentity want;
  };
  auto s = std::make_shared<Same>();
  auto* same = app.add_subcommand("same-case", "exit 0 if CASE_DIR is this run, finished (else 1)");
  same->add_option("case_dir", s->case_dir, "case folder")->required();
  same->add_option("--d3", s->want.d3)->required();
  same->add_option("--seed", s->want.seed)->required();
  same->add_option("--n-grains", s->want.n_grains)->required();
  same->add_option("--target-strain", s->want.target_strain)->required();
  same->add_option("--rate-factor", s->want.rate_factor)->required();
  same->add_option("--strain-rate", s->want.strain_rate)->required();
  same->add_option("--dt-safety", s->want.dt_safety, "time step factor (a case.json without one: 0.2)");
  same->add_option("--pack", s->want.pack, "extra pack options (space separated; none: '')");
  same->add_option("--vars", s->want.vars, "in.biaxial settings (space separated; none: '')");
  same->callback([s, &status] {
    // 2, not 1: a case.json that cannot be read is no answer (the runner stops on it).
    try {
      status = is_same_finished_case(s->case_dir, s->want) ? 0 : 1;
    } catch (const std::exception& e) {
      fmt::print(stderr, "fdem_case same-case: {}\n", e.what());
      status = 2;
    }
  });

  struct Packings {
    std::string committed, regenerated;
  };
  auto p = std::make_shared<Packings>();
  auto* sp = app.add_subcommand("same-packing", "exit 0 if a regenerated packing.json is the committed one "
                                                "(else 1 and what differs)");
  sp->add_option("committed", p->committed, "packing.json of the committed case")->required();
  sp->add_option("regenerated", p->regenerated, "packing.json of the regenerated packing")->required();
  sp->callback([p, &status] {
    if (const auto d = packing_file_difference(p->committed, p->regenerated)) {
      fmt::print(stderr, "{} and {} differ at {}\n", p->committed, p->regenerated, *d);
      status = 1;
    }
  });
}

}  // namespace fdem::study::cli
