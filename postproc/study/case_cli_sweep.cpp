// fdem_case sweep-knob, sweep-case: the speed×accuracy sweep's knobs and one case of it
// (bench/speed_accuracy.sh; sweep_case.h).
#include "postproc/study/case_commands.h"
#include "postproc/study/sweep_case.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>
#include <string>

namespace fdem::study::cli {

void add_sweep_commands(CLI::App& app, int& /*status*/) {
  struct Opts {
    std::string knob, what;
    SweepCase c;
  };
  auto o = std::make_shared<Opts>();

  auto* knob = app.add_subcommand("sweep-knob", "a knob of the speed×accuracy sweep: its values (the default "
                                                "first), its default or its reference value");
  knob->add_option("knob", o->knob, "circles, dt_safety, rate, n_grains, servo_gain, damping_shear, skin, integrator")
      ->required();
  knob->add_option("what", o->what, "values | default | reference")
      ->required()
      ->check(CLI::IsMember({"values", "default", "reference"}));
  knob->callback([o] {
    const SweepKnob& k = sweep_knob(o->knob);
    if (o->what == "values") fmt::print("{}\n", fmt::join(k.values, " "));
    if (o->what == "default") fmt::print("{}\n", k.values.front());
    if (o->what == "reference") fmt::print("{}\n", k.reference);
  });

  auto* sc = app.add_subcommand("sweep-case", "one case of the speed×accuracy sweep: its row appended to "
                                              "CSV_DIR/KNOB.csv (skipped if there)");
  SweepCase& c = o->c;
  sc->add_option("--source", c.source_dir, "the source tree (the solver runs there)")->required();
  sc->add_option("--build", c.build, "the build tree (fourier_gen, liggghts_fdem, fdem_metrics)")->required();
  sc->add_option("--out", c.out, "the sweep's folder (cases, shared packings)")->required();
  sc->add_option("--csv-dir", c.csv_dir, "where KNOB.csv is")->required();
  sc->add_option("--n", c.n_grains, "grains (unless the knob sets them)")->required();
  sc->add_option("--target", c.target, "eps_a to shear to")->required();
  sc->add_option("knob", c.knob, "the knob")->required();
  sc->add_option("value", c.value, "its value")->required();
  sc->add_option("d3", c.d3, "D3 of the sample")->required();
  sc->add_option("seed", c.seed, "seed of the sample")->required();
  sc->callback([o] { run_sweep_case(o->c); });
}

}  // namespace fdem::study::cli
