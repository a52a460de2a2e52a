// fix fdem/neighbor_trigger (docs/fix_fdem_neighbor_trigger.md) rebuilds the neighbour
// lists on an atom's non-affine motion only. Its promise: no contact is ever missed. The
// test squeezes a loose clump packing by a prescribed homogeneous deformation, fast and
// with a small skin, so that contacts form all the time, mostly by the affine approach
// the trigger no longer measures, and the lists are rebuilt often; on 2 ranks. At every
// step every pair of spheres of two grains that overlaps, found by brute force from the
// dumped positions, must be a contact of the pair style (compute pair/gran/local reports
// the touching pairs of the neighbour lists). With the lists rebuilt every 200 steps
// instead, the same check finds 1 666 874 of 1 676 131 overlaps missed (measured).
#include "integrator_runs.h"
#include "run_helpers.h"

#include "core/packing_reader.h"
#include "core/periodic.h"

#include <gtest/gtest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>

namespace {

using namespace fdem::test;

// in.biaxial with every sphere, every contact and the box written at every shear step.
// The packing squeezed at given rates, with every sphere, every contact and the box
// written at every step.
const char* kScript = R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
compute touching all pair/gran/local id
dump s all custom 1 ${out}/spheres.dump id x y radius
dump_modify s sort id format "%d %.17g %.17g %.17g"
dump c all local 1 ${out}/contacts.dump c_touching[1] c_touching[2]
dump_modify c format "%.0f %.0f"
variable now equal step
variable box_x equal lx
variable box_y equal ly
fix box all print 1 "${now} ${box_x} ${box_y}" file ${out}/box.txt screen no
compute sv all fdem/stress/virial
fix squeeze all fdem/biaxial stress sv x erate -10 y erate -15 every 100000
thermo_style custom step
run ${steps}
)";

// The end of a run's screen output, for a failure message.
std::string output_tail(const RunResult& r) {
  return r.output.substr(r.output.size() > 3000 ? r.output.size() - 3000 : 0);
}

// What two runs that must agree to the bit are compared by: every sphere's position and
// every contact at every dumped step (the spheres.dump and contacts.dump of the scripts).
std::string positions_and_contacts(const std::string& out) {
  return slurp(out + "/spheres.dump") + slurp(out + "/contacts.dump");
}

std::map<long, std::pair<double, double>> read_boxes(const std::string& path) {
  std::map<long, std::pair<double, double>> boxes;
  for (const auto& [step, values] : read_printed_rows(path))
    if (values.size() == 2) boxes[step] = {values[0], values[1]};
  return boxes;
}

TEST(PluginNeighborTrigger, NoContactIsEverMissed) {
  const std::string packing = generated_packing("neighbor_trigger", 60, "0.12");
  // Atom tag k + 1 is circle k of the packing, in grain order (fdem/insert).
  std::vector<int> grain_of_tag = {-1};
  const auto circles = fdem::read_packing(packing, {false}).circles;
  for (std::size_t g = 0; g < circles.size(); ++g) grain_of_tag.insert(grain_of_tag.end(), circles[g].size(), int(g));
  const std::string out = work_dir("neighbor_trigger");
  std::filesystem::remove_all(out);
  write_text(out + ".in", kScript);
  // A skin of 20 µm (the study's is 1 mm): the lists are rebuilt every ten steps or so.
  const auto r = run_driver(out + ".in",
                            {{"packing", packing}, {"out", out}, {"neighbor_trigger", "affine"},
                             {"skin", "2e-5"}, {"steps", "3000"}},
                            2, out + ".log");
  ASSERT_EQ(r.exit_code, 0) << output_tail(r);
  // The shear run's own count, the last "Neighbor list builds" of the log.
  const std::regex count(R"(Neighbor list builds = (\d+))");
  long builds = -1;
  for (std::sregex_iterator it(r.output.begin(), r.output.end(), count), end; it != end; ++it)
    builds = std::stol((*it)[1]);
  const auto spheres = read_dump(out + "/spheres.dump");
  const auto contacts = read_dump(out + "/contacts.dump");
  const auto boxes = read_boxes(out + "/box.txt");
  ASSERT_GT(spheres.size(), 2900u);
  ASSERT_EQ(spheres.size(), contacts.size());
  std::printf("%zu steps, %ld neighbour-list builds\n", spheres.size(), builds);
  EXPECT_GT(builds, 50) << "too few rebuilds for the test to reach the trigger";

  long checked = 0;
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const DumpSnapshot& s = spheres[k];
    ASSERT_EQ(contacts[k].step, s.step);
    if (!boxes.count(s.step) || !boxes.count(s.step - 1)) continue;  // the setup's dump
    const auto [lx, ly] = boxes.at(s.step);
    // compute pair/gran/local re-evaluates the pairs across a periodic boundary on the
    // ghosts of the step's start, before the box move at its end: an overlap below that
    // move is no missed contact.
    const double stale = std::fabs(lx - boxes.at(s.step - 1).first) +
                         std::fabs(ly - boxes.at(s.step - 1).second) + 1e-12;
    std::set<std::pair<int, int>> listed;
    for (const auto& c : contacts[k].rows) {
      const int a = static_cast<int>(c[0]), b = static_cast<int>(c[1]);
      listed.insert({std::min(a, b), std::max(a, b)});
    }
    const auto& rows = s.rows;
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::size_t j = i + 1; j < rows.size(); ++j) {
        const int ti = static_cast<int>(rows[i][0]), tj = static_cast<int>(rows[j][0]);
        if (grain_of_tag.at(ti) == grain_of_tag.at(tj)) continue;
        const double dx = fdem::minimum_image(rows[j][1] - rows[i][1], lx);
        const double dy = fdem::minimum_image(rows[j][2] - rows[i][2], ly);
        const double reach = rows[i][3] + rows[j][3];
        if (std::hypot(dx, dy) >= reach - stale) continue;
        ++checked;
        EXPECT_TRUE(listed.count({std::min(ti, tj), std::max(ti, tj)}))
            << "step " << s.step << ": spheres " << ti << " and " << tj << " overlap by "
            << reach - std::hypot(dx, dy) << " m but are no contact";
      }
  }
  std::printf("%ld overlapping sphere pairs checked against the contacts\n", checked);
  EXPECT_GT(checked, 1000);
}

}  // namespace

// The project's build keeps one exclusion key per atom; a second exclusion (here of
// the pairs of two spheres of one grain, which the body excludes anyway) leaves the
// builds to LIGGGHTS's own function, with the same lists: the same bits as without it,
// and the log no longer says the bins are kept in rows.
TEST(PluginNeighborTrigger, ListsTheRowsCannotBuildAreLeftToLiggghts) {
  const std::string packing = generated_packing("neighbor_trigger", 60, "0.12");
  std::map<std::string, std::string> dumps, logs;
  for (const std::string exclusion : {"none", "group"}) {
    const std::string out = work_dir("neighbor_rows_fallback_" + exclusion);
    std::filesystem::remove_all(out);
    std::string script = kScript;
    if (exclusion == "group")
      script.insert(script.find("run ${steps}"), "group first id 1\ngroup second id 2\n"
                                                   "neigh_modify exclude group first second\n");
    write_text(out + ".in", script);
    const auto r = run_driver(out + ".in",
                              {{"packing", packing}, {"out", out}, {"neighbor_trigger", "affine"},
                               {"skin", "2e-5"}, {"steps", "300"}},
                              1, out + ".log");
    ASSERT_EQ(r.exit_code, 0) << output_tail(r);
    dumps[exclusion] = positions_and_contacts(out);
    logs[exclusion] = r.output;
  }
  // The log names the walk at each run whose walk differs from the run before: the
  // shear's is the last line.
  const auto last_walk = [](const std::string& log) {
    const std::size_t at = log.rfind("fdem: neighbour-list builds walk");
    return at == std::string::npos ? std::string() : log.substr(at, log.find('\n', at) - at);
  };
  EXPECT_NE(last_walk(logs["none"]).find("kept in rows"), std::string::npos) << last_walk(logs["none"]);
  EXPECT_NE(last_walk(logs["group"]).find("one z layer of bins (stencil planar)"), std::string::npos)
      << last_walk(logs["group"]);
  ASSERT_GT(dumps["none"].size(), 50000u);
  EXPECT_TRUE(dumps["none"] == dumps["group"]) << "positions or contacts differ";
}

// Each run ends with LAMMPS's own rebuild settings back (post_run): after `unfix`, a run
// rebuilds on LAMMPS's distance check again. Had the settings stayed the trigger's (no
// distance check, every step skipped), the second run would build its lists only once.
TEST(PluginNeighborTrigger, AfterUnfixLammpsChecksTheDistanceAgain) {
  const std::string packing = generated_packing("neighbor_trigger", 60, "0.12");
  const std::string out = work_dir("neighbor_trigger_unfix");
  std::filesystem::remove_all(out);
  write_text(out + ".in", R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
compute sv all fdem/stress/virial
fix squeeze all fdem/biaxial stress sv x erate -10 y erate -15 every 100000
thermo_style custom step
run 500
unfix neighbor_trigger
run 500
)");
  const auto r = run_driver(out + ".in",
                            {{"packing", packing}, {"out", out}, {"neighbor_trigger", "affine"}, {"skin", "2e-5"}},
                            1, out + ".log");
  ASSERT_EQ(r.exit_code, 0) << output_tail(r);
  const std::regex count(R"(Neighbor list builds = (\d+))");
  std::vector<long> builds;
  for (std::sregex_iterator it(r.output.begin(), r.output.end(), count), end; it != end; ++it)
    builds.push_back(std::stol((*it)[1]));
  ASSERT_GE(builds.size(), 2u) << r.output;
  EXPECT_GT(builds.back(), 5) << "the run after unfix did not check the distance";
}

// The planar stencil holds only while every atom has one z: each build checks. Between
// two runs the largest disc is set onto the second largest, lifted out of the plane by
// 0.9 of their radii's sum: a bin layer of the lists or more away (bins of half the
// cutoff, about one largest radius), yet overlapping it in 3D. The run after that must
// walk LIGGGHTS's whole stencil: the same positions and contacts as `stencil full`, the
// lifted pair among the contacts. With the stencil cut, the two discs would sit in bins
// that no build compares.
TEST(PluginNeighborTrigger, AnAtomOutOfThePlaneGetsTheFullStencil) {
  const std::string packing = generated_packing("neighbor_trigger_discs", 60, "0");
  const auto circles = fdem::read_packing(packing, {false}).circles;
  // Atom tag k + 1 is grain k's one circle (fdem/insert).
  std::vector<std::pair<double, int>> by_radius;
  for (std::size_t g = 0; g < circles.size(); ++g) by_radius.push_back({circles[g].at(0).r, int(g) + 1});
  std::sort(by_radius.rbegin(), by_radius.rend());
  const int lifted = by_radius[0].second, below = by_radius[1].second;
  const double lift = 0.9 * (by_radius[0].first + by_radius[1].first);
  std::map<std::string, std::string> dumps;
  for (const std::string stencil : {"full", "planar"}) {
    const std::string out = work_dir("neighbor_out_of_plane_" + stencil);
    std::filesystem::remove_all(out);
    write_text(out + ".in", R"(variable scripts index input_scripts
include ${scripts}/in.fdem_defaults
include ${scripts}/in.fdem_setup
compute touching all pair/gran/local id
thermo_style custom step
run 20
variable bx equal x[${below}]
variable by equal y[${below}]
variable bz equal z[${below}]+${lift}
set atom ${lifted} x ${bx} y ${by} z ${bz}
dump s all custom 1 ${out}/spheres.dump id x y z
dump_modify s sort id format "%d %.17g %.17g %.17g"
dump c all local 1 ${out}/contacts.dump c_touching[1] c_touching[2]
dump_modify c format "%.0f %.0f"
run 5
)");
    const auto r = run_driver(out + ".in",
                              {{"packing", packing}, {"out", out}, {"neighbor_trigger", "affine"},
                               {"neighbor_stencil", stencil}, {"lifted", std::to_string(lifted)},
                               {"below", std::to_string(below)}, {"lift", fmt::format("{:.17g}", lift)}},
                              1, out + ".log");
    ASSERT_EQ(r.exit_code, 0) << output_tail(r);
    dumps[stencil] = positions_and_contacts(out);
    if (stencil == "full") {
      bool lifted_pair = false;
      for (const auto& snapshot : read_dump(out + "/contacts.dump"))
        for (const auto& c : snapshot.rows)
          lifted_pair = lifted_pair || (std::set<int>{int(c[0]), int(c[1])} == std::set<int>{lifted, below});
      ASSERT_TRUE(lifted_pair) << "discs " << lifted << " and " << below << " do not touch out of the plane";
    }
  }
  EXPECT_TRUE(dumps["full"] == dumps["planar"]) << "positions or contacts differ";
}

// `stencil planar` walks only the bins of the atoms' one z layer, kept in rows by the
// project's build (FdemNeighbor); `stencil full` is LIGGGHTS's own build over its 3D
// stencil. The bins left out are empty and the rows hold the linked bins' atoms in their
// order, so every list, force and position is LIGGGHTS's to the bit, through hundreds of
// rebuilds, with contact histories handed over, and on 1 and 2 ranks (ghosts in the
// lists; each rank cuts its own stencils).
TEST(PluginNeighborTrigger, PlanarBuildGivesLiggghtsOwnBitsOnOneAndTwoRanks) {
  const std::string packing = generated_packing("neighbor_trigger", 60, "0.12");
  const std::regex count(R"(Neighbor list builds = (\d+))");
  const std::string announcement = "fdem: neighbour-list builds walk the atoms' one z layer of bins, kept in rows";
  for (const int np : {1, 2}) {
    std::map<std::string, std::string> dumps, logs;
    for (const std::string stencil : {"full", "planar"}) {
      const std::string out = work_dir("neighbor_stencil_" + stencil + std::to_string(np));
      std::filesystem::remove_all(out);
      write_text(out + ".in", kScript);
      const auto r = run_driver(out + ".in",
                                {{"packing", packing}, {"out", out}, {"neighbor_trigger", "affine"},
                                 {"neighbor_stencil", stencil}, {"skin", "2e-5"}, {"steps", "600"}},
                                np, out + ".log");
      ASSERT_EQ(r.exit_code, 0) << output_tail(r);
      dumps[stencil] = positions_and_contacts(out);
      logs[stencil] = r.output;
    }
    EXPECT_NE(logs["planar"].find(announcement), std::string::npos) << np << " ranks";
    EXPECT_EQ(logs["full"].find(announcement), std::string::npos) << np << " ranks";
    ASSERT_GT(dumps["full"].size(), 100000u);
    EXPECT_TRUE(dumps["full"] == dumps["planar"]) << "positions or contacts differ on " << np << " ranks";
    long builds = -1;
    for (std::sregex_iterator it(logs["planar"].begin(), logs["planar"].end(), count), end; it != end; ++it)
      builds = std::stol((*it)[1]);
    EXPECT_GT(builds, 30) << "too few rebuilds to compare";
  }
}
