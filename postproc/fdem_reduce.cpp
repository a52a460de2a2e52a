// fdem_reduce: recomputes the shear stage's stress and micromechanics from the per-step
// dumps of a run (docs/fdem_reduce.md), and writes rose diagrams.
// All or nothing: every step is read and reduced before the first output is written,
// and the outputs are renamed into place together (core/atomic_file.h AtomicFileSet),
// so an error leaves OUT_DIR as it was. Every error names the file (and line).
#include "postproc/reduce_dumps.h"
#include "postproc/rose_diagram.h"

#include "core/atomic_file.h"

#include "fdem_version.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace {

namespace fs = std::filesystem;

// The folder of the figure scripts (postproc/figures): --figure-scripts, else the source
// tree's, else the installed one (PREFIX/share/fourierdem/figures next to PREFIX/bin).
std::string figure_scripts_dir(const std::string& given) {
  if (!given.empty()) return given;
  std::error_code ec;
  if (fs::is_regular_file(fs::path(FDEM_FIGURE_SCRIPTS_DIR) / "rose_diagram.gp", ec)) return FDEM_FIGURE_SCRIPTS_DIR;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  const fs::path installed = exe.parent_path().parent_path() / "share" / "fourierdem" / "figures";
  if (!ec && fs::is_regular_file(installed / "rose_diagram.gp", ec)) return installed.string();
  return FDEM_FIGURE_SCRIPTS_DIR;
}

// The rose diagram of one step as PNG bytes: the CSV text drawn by rose_diagram.gp in a
// temporary folder (gnuplot started without a shell). Throws naming the step.
std::string rose_png(const std::string& script, const std::string& csv, const fdem::ReducedStep& r,
                     const std::string& label) {
  char tmpl[] = "/tmp/fdem_rose_XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("--rose-png: cannot create a temporary folder");
  const fs::path dir(tmpl);
  const fs::path data = dir / "rose.csv", png = dir / "rose.png";
  { std::ofstream(data, std::ios::binary) << csv; }
  std::vector<std::string> args{
      "gnuplot", "-e",
      fmt::format("rose='{}'; out='{}'; label='{}'; ac={:.6g}; an={:.6g}; at={:.6g}", data.string(), png.string(),
                  label, r.micro.fabric.magnitude, r.micro.forces.normal.magnitude,
                  r.micro.forces.tangential.magnitude),
      script};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  int status = -1;
  if (posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv.data(), environ) == 0) waitpid(pid, &status, 0);
  std::string bytes;
  if (status == 0 && fs::exists(png)) {
    std::ifstream in(png, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  fs::remove_all(dir);
  if (bytes.empty())
    throw std::runtime_error(fmt::format("--rose-png: gnuplot {} failed for step {} (status {}; is gnuplot installed?)",
                                         script, r.cell.step, status));
  return bytes;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Recompute stress, fabric, force anisotropy, blocking moment and rotation "
               "mobility from FourierDEM micromechanics dumps"};
  app.set_version_flag("--version", fdem::version_line("fdem_reduce"), "print the version and exit");
  std::string dump_dir, out_dir;
  int rose_bins = 36;
  bool per_grain = false, rose_png_flag = false;
  std::string scripts;
  std::vector<std::int64_t> wanted;
  app.add_option("dumps", dump_dir, "directory with contacts.<step>.csv and grains.<step>.csv")
      ->required();
  app.add_option("-o,--out", out_dir, "output directory (created if missing)")->required();
  app.add_option("--rose-bins", rose_bins, "bins over [-pi, pi) of rose.<step>.csv; 0: none")
      ->check(CLI::Range(0, 3600));
  app.add_flag("--per-grain", per_grain, "also write grains_micro.<step>.csv");
  app.add_flag("--rose-png", rose_png_flag,
               "also draw rose.<step>.png from each rose.<step>.csv (gnuplot, postproc/figures/rose_diagram.gp)");
  app.add_option("--figure-scripts", scripts, "folder of rose_diagram.gp (default: the source tree's or the installed one)");
  app.add_option("--step", wanted,
                 "reduce only these steps (repeatable); each must have both dump files")
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos && s.size() <= 18
                       ? ""
                       : "'" + s + "' is not a step number (a whole number >= 0)";
          },
          "STEP", "step"));
  CLI11_PARSE(app, argc, argv);

  try {
    if (rose_png_flag && rose_bins == 0) throw std::runtime_error("--rose-png needs the rose diagrams (--rose-bins > 0)");
    const std::string rose_script = (fs::path(figure_scripts_dir(scripts)) / "rose_diagram.gp").string();
    if (rose_png_flag && !fs::is_regular_file(rose_script))
      throw std::runtime_error(fmt::format("--rose-png: {} not found (--figure-scripts DIR)", rose_script));
    const std::vector<std::int64_t> dumped = fdem::dump_steps(dump_dir);
    std::vector<std::int64_t> steps = dumped;
    if (!wanted.empty()) {
      const std::set<std::int64_t> unique(wanted.begin(), wanted.end());
      steps.assign(unique.begin(), unique.end());
      for (std::int64_t s : steps)
        if (!std::binary_search(dumped.begin(), dumped.end(), s))
          throw std::runtime_error(fmt::format(
              "{}: step {} was requested (--step) but {} and {} are not there ({} dumped steps{})",
              (fs::path(dump_dir) / fdem::contact_dump_name(s)).string(), s, fdem::contact_dump_name(s),
              fdem::grain_dump_name(s), dumped.size(),
              dumped.empty() ? "" : fmt::format(", {}..{}", dumped.front(), dumped.back())));
    }
    if (steps.empty())
      throw std::runtime_error(fmt::format("{}: no contacts.<step>.csv / grains.<step>.csv pairs", dump_dir));
    // Everything is computed first; nothing is written unless every step reduces.
    fdem::AtomicFileSet outputs;
    std::string csv;
    for (const std::string& c : fdem::reduced_columns()) csv += (csv.empty() ? "" : ",") + c;
    csv += '\n';
    for (std::int64_t step : steps) {
      const fdem::ReducedStep r = fdem::reduce_dump_step(dump_dir, step);
      fdem::append_reduced_row(csv, r);
      if (rose_bins > 0) {
        const std::string rose = fdem::rose_csv(fdem::rose_diagram(r.contacts, r.micro, rose_bins));
        if (rose_png_flag)
          outputs.add((fs::path(out_dir) / fmt::format("rose.{}.png", step)).string(),
                      rose_png(rose_script, rose, r,
                               fmt::format("step {}: {} contacts", step, r.contacts.size())));
        outputs.add((fs::path(out_dir) / fmt::format("rose.{}.csv", step)).string(), rose);
      }
      if (per_grain)
        outputs.add((fs::path(out_dir) / fmt::format("grains_micro.{}.csv", step)).string(),
                    fdem::per_grain_csv(r));
    }
    outputs.add((fs::path(out_dir) / "micro.csv").string(), csv);
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec) throw std::runtime_error(fmt::format("{}: cannot create the output directory: {}", out_dir, ec.message()));
    outputs.commit();
    std::cout << fmt::format("fdem_reduce: {} steps ({}..{}) -> {}/micro.csv\n", steps.size(),
                             steps.front(), steps.back(), out_dir);
  } catch (const std::exception& e) {
    std::cerr << "fdem_reduce: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
