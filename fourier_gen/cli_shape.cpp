// fourier_gen shape: one grain contour from a spectrum and a seed, as CSV x,y.
#include <random>

#include "core/fourier_contour.h"
#include "fourier_gen/cli_commands.h"
#include "fourier_gen/cli_output.h"
#include "fourier_gen/cli_spectrum_options.h"
#include "fourier_gen/grain_files.h"

namespace fdem::cli {

void add_shape_command(CLI::App& app) {
  struct Opts {
    SpectrumOptions spec;
    std::uint64_t seed = 1;
    std::string out;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("shape", "generate one grain contour (CSV x,y in metres, origin at the area centroid)");
  o->spec.add_to(cmd, true);
  cmd->add_option("--seed", o->seed, "seed of the random phases")->check(seed())->capture_default_str();
  cmd->add_option("--out", o->out, "output contour CSV")->required()->check(output_file());
  cmd->callback([o] {
    refuse_output_over_input({{"--spectrum", o->spec.spectrum_file}}, {{"--out", o->out}});
    std::mt19937_64 rng(o->seed);
    const GrainShape g = random_grain_shape(o->spec.spectrum(), rng);
    write_contour_csv(o->out, grain_contour(g, o->spec.r0, o->spec.contour_points(g.spectrum)));
  });
}

}  // namespace fdem::cli
