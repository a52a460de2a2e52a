// fourier_gen figure: the paper's Figure 2 (grains at D3 = 0, 0.06, 0.12, 0.18 with their
// ODEC circles) as a PNG and as VTK PolyData for ParaView.
#include <filesystem>
#include <random>

#include <fmt/format.h>

#include "core/fourier_contour.h"
#include "core/atomic_file.h"
#include "fourier_gen/cli_commands.h"
#include "fourier_gen/cli_output.h"
#include "fourier_gen/figure_grains.h"
#include "fourier_gen/odec.h"

namespace fdem::cli {

void add_figure_command(CLI::App& app) {
  struct Opts {
    std::string out_dir;
    std::uint64_t seed = 3;
    double r0 = 0.0065;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("figure", "Figure 2: grains at D3 = 0, 0.06, 0.12, 0.18 with ODEC circles (PNG + .vtp)");
  cmd->add_option("--out-dir", o->out_dir, "output directory (figure2.png, figure2_contours.vtp, figure2_circles.vtp)")->required();
  cmd->add_option("--seed", o->seed, "seed of the phases (the same phases for every panel)")
      ->check(seed())->capture_default_str();
  cmd->add_option("--r0", o->r0, "mean radius (m)")->check(length_m())->capture_default_str();
  cmd->callback([o] {
    // The folder is created if missing, its parent is not (like every output's folder).
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_directory(o->out_dir, ec)) {
      check_output_file(o->out_dir);  // parent exists; refuses a FIFO, device, dangling link
      if (!fs::create_directory(o->out_dir, ec) && !fs::is_directory(o->out_dir))
        throw std::runtime_error(fmt::format("{}: cannot create folder: {}", o->out_dir, ec.message()));
    }
    for (const char* f : {"figure2.png", "figure2_contours.vtp", "figure2_circles.vtp"})
      check_output_file((fs::path(o->out_dir) / f).string());
    std::vector<FigureGrain> grains;
    const char* letters = "abcd";
    int k = 0;
    for (double d3 : {0.0, 0.06, 0.12, 0.18}) {
      SpectrumLaw law;
      law.d3 = d3;
      std::mt19937_64 rng(o->seed);  // same phases: the panels differ only by D3
      const Polygon c = grain_contour(random_grain_shape(spectrum_from_law(law), rng), o->r0);
      grains.push_back({fmt::format("({}) D_3 = {:.2f}", letters[k++], d3), c, odec_cluster(c, o->r0)});
    }
    const std::filesystem::path d(o->out_dir);
    write_grains_vtp((d / "figure2_contours.vtp").string(), (d / "figure2_circles.vtp").string(), grains, 3.0 * o->r0);
    plot_grains_png((d / "figure2.png").string(), grains);
  });
}

}  // namespace fdem::cli
