// fourier_gen restate: a packing folder of a packing's grains at the poses of a grain dump
// of fix fdem/dump, in the dump's cell (core/packing_restate.h). Written all or nothing.
// The folder holds packing.json, grains.csv and circles.csv. No contours: a state of a
// run has its grains in contact, their circles overlapping by the contact overlaps, and
// contours (which enclose the circles) would overlap too, which a packing must not; the
// state is the circles' (fdem/insert inserts circles). --out is replaced whole
// (write_folder_atomically), never the source packing.
#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/micro_dump.h"
#include "core/packing_restate.h"
#include "core/shape_indices.h"
#include "fourier_gen/cli_commands.h"
#include "fourier_gen/cli_output.h"
#include "fourier_gen/packing_writer.h"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace fdem::cli {
namespace {

struct Opts {
  std::string packing, dump, out;
  bool force = false;
};

std::string number(double v) { return fmt::format("{}", v); }  // shortest exact form

// A grain's shape does not change with its pose: the shape index columns of the source
// grains.csv (docs/formats.md), by grain id, as text; empty if it has none (an older
// packing).
std::vector<std::string> shape_index_fields(const std::string& packing, std::size_t n) {
  const CsvTable t = read_csv_table(packing + "/grains.csv");
  for (const std::string& name : shape_index_names())
    if (!t.has(name)) return {};
  std::vector<std::string> by_id(n);
  for (const std::vector<double>& row : t.rows) {
    std::string& fields = by_id.at(static_cast<std::size_t>(row[t.column("id")]));
    for (const std::string& name : shape_index_names()) fields += "," + number(row[t.column(name)]);
  }
  return by_id;
}

void run(const Opts& o) {
  // --out is replaced whole: the source packing would lose its contours and template library.
  refuse_output_over_input({{"packing", o.packing}}, {{"--out", o.out}});
  check_packing_target(o.out, o.force);  // before the work, not after it
  const Packing original = read_packing(o.packing, {/*contours=*/false});
  std::vector<std::size_t> dump_lines;
  const GrainDump state = read_grain_dump(o.dump, &dump_lines);
  const Packing p = restate_packing(original, state, o.dump, dump_lines);

  nlohmann::json meta = p.meta;
  meta["Lx"] = p.Lx;
  meta["Ly"] = p.Ly;
  meta["files"] = {{"grains", "grains.csv"}, {"circles", "circles.csv"}};
  meta["restated"] = {{"from", o.packing}, {"dump", o.dump}, {"step", state.cell.step}};
  // The generator's statistics describe its shapes, still these, and its cell, no longer.
  if (meta.contains("stats") && meta["stats"].contains("solid_fraction")) {
    double area = 0;
    for (const PackingGrain& g : p.grains) area += g.area;
    meta["stats"]["solid_fraction"] = area / (p.Lx * p.Ly);
  }
  const std::vector<std::string> shape = shape_index_fields(o.packing, p.grains.size());
  std::string grains = "id,x,y,theta,r0,area,mass,inertia", circles = "id,x,y,r\n";
  if (!shape.empty()) grains += fmt::format(",{}", fmt::join(shape_index_names(), ","));
  grains += "\n";
  for (std::size_t i = 0; i < p.grains.size(); ++i) {
    const PackingGrain& g = p.grains[i];
    grains += fmt::format("{},{},{},{},{},{},{},{}{}\n", g.id, number(g.x), number(g.y), number(g.theta),
                          number(g.r0), number(g.area), number(g.mass), number(g.inertia),
                          shape.empty() ? "" : shape[i]);
    for (const PackingCircle& c : p.circles[i])
      circles += fmt::format("{},{},{},{}\n", c.id, number(c.x), number(c.y), number(c.r));
  }
  const std::vector<std::pair<std::string, std::string>> files{
      {"packing.json", meta.dump(2) + "\n"}, {"grains.csv", grains}, {"circles.csv", circles}};
  write_folder_atomically(o.out, o.force, [&](const std::filesystem::path& tmp) {
    for (const auto& [name, text] : files)
      write_file_atomically((tmp / name).string(), [&](std::ostream& out) { out << text; });
  });
  std::cout << fmt::format("restate: {} grains of {} at step {} of {}, cell {} x {} m: {}\n", p.grains.size(),
                           o.packing, state.cell.step, o.dump, p.Lx, p.Ly, o.out);
}

}  // namespace

void add_restate_command(CLI::App& app) {
  auto opts = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand(
      "restate", "a packing's grains at the poses of a fix fdem/dump grain file, in its cell (a new run from a "
                 "state of another); each grain moved rigidly");
  cmd->add_option("packing", opts->packing, "the packing folder the run started from")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("grains_dump", opts->dump, "grains.STEP.csv of fix fdem/dump")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out, "packing folder to write (not the source packing)")->required();
  cmd->add_flag("--force", opts->force, "replace an existing packing folder (whole: none of its files stays)");
  cmd->callback([opts] { run(*opts); });
}

}  // namespace fdem::cli
