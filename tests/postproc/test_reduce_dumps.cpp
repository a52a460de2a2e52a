#include "postproc/reduce_dumps.h"
#include "postproc/rose_diagram.h"

#include "synthetic_contacts.h"
#include "temp_dir.h"  // tests/core

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace fdem;
namespace fs = std::filesystem;

namespace {

struct Sample {
  ContactList contacts;
  std::vector<BodyRotation> bodies;
  CellHeader cell{4000, 0.31, 0.29, 1.0};
};

Sample synthetic_sample() {
  Sample s;
  fdem::testing::SecondOrderLaw law{0.3, 1.3, 0.4, 1.2, 0.2, 1.1, 500.0, -1.0};
  s.contacts = fdem::testing::draw_contacts(law, 20000, 21);
  for (const Contact& c : s.contacts)
    for (std::int64_t id : {c.body_p, c.body_q}) s.bodies.push_back({id, 1e-3 * std::sin(id)});
  return s;
}

// Writes the dumps of `s` into `dir`.
void write_dumps(const Sample& s, const fs::path& dir) {
  write_contact_dump((dir / contact_dump_name(s.cell.step)).string(), {s.cell, s.contacts});
  GrainDump grains{s.cell, {}};
  for (const BodyRotation& b : s.bodies) grains.grains.push_back({b.id, 0, 0, 0, b.rotation});
  write_grain_dump((dir / grain_dump_name(s.cell.step)).string(), grains);
}

}  // namespace

TEST(ReduceDumps, ReproducesTheInMemoryResultBitForBit) {
  const Sample s = synthetic_sample();
  const fdem::test::TempDir tmp("reduce_exact");
  const fs::path dir = tmp.path;
  write_dumps(s, dir);
  ASSERT_EQ(dump_steps(dir.string()), std::vector<std::int64_t>{4000});
  const ReducedStep r = reduce_dump_step(dir.string(), 4000);
  const Micromechanics direct =
      compute_micromechanics(s.contacts, s.bodies, s.cell.lx * s.cell.ly, s.cell.thickness);
  EXPECT_EQ(micromechanics_values(r.micro), micromechanics_values(direct));
  EXPECT_EQ(r.micro.stress, direct.stress);
}

TEST(ReduceDumps, HeadersMustAgree) {
  Sample s = synthetic_sample();
  const fdem::test::TempDir tmp("reduce_mismatch");
  const fs::path dir = tmp.path;
  write_dumps(s, dir);
  s.cell.lx *= 1.01;
  write_contact_dump((dir / contact_dump_name(s.cell.step)).string(), {s.cell, s.contacts});
  EXPECT_THROW(reduce_dump_step(dir.string(), 4000), std::runtime_error);
}

TEST(RoseDiagram, HistogramIntegratesToOneAndFollowsTheFit) {
  const Sample s = synthetic_sample();
  const Micromechanics m = compute_micromechanics(s.contacts, s.bodies, 1.0, 1.0);
  const auto bins = rose_diagram(s.contacts, m, 18);
  double integral = 0, worst_density = 0, worst_fn = 0, worst_ft = 0;
  std::size_t counted = 0;
  for (const RoseBin& b : bins) {
    integral += b.density * (b.theta_hi - b.theta_lo);
    counted += b.n_contacts;
    worst_density = std::max(worst_density, std::abs(b.density - b.density_fit) * 2 * M_PI);
    worst_fn = std::max(worst_fn, std::abs(b.mean_fn - b.fn_fit) / m.forces.f0);
    worst_ft = std::max(worst_ft, std::abs(b.mean_ft - b.ft_fit) / m.forces.f0);
  }
  EXPECT_NEAR(integral, 1.0, 1e-12);
  EXPECT_EQ(counted, 2 * s.contacts.size());
  // Bin averages of a cos 2θ law over 20° bins lose at most 1 − sinc(20°) ≈ 2 % of the
  // amplitude; with 20000 contacts the sampling noise per bin is a few percent.
  EXPECT_LT(worst_density, 0.08);
  EXPECT_LT(worst_fn, 0.08);
  EXPECT_LT(worst_ft, 0.06);
  // Opposite bins hold the same contacts.
  for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(bins[k].n_contacts, bins[k + 9].n_contacts);
}
