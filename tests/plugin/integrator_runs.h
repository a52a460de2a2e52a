#pragma once
// Runs of in.biaxial (consolidation, then a short shear) of one generated packing with a
// chosen integrator of the grains, for the tests that compare integrators, ranks and
// resumed runs (test_disc_path.cpp, test_rigid2d.cpp). DEM is chaotic: two integrators of
// the same equations are, after the first contact events, two realisations of one
// loading, so their curves are compared statistically.
#include "core/csv_table.h"

#include <string>

namespace fdem::test {

constexpr int kIntegratorRunOutputEvery = 200;
inline const std::string kIntegratorRunShearStrain = "0.01";

// A packing folder written by `fourier_gen pack --seed 4` (radii 4–8 mm), anew.
std::string generated_packing(const std::string& name, int n, const std::string& d3);

struct IntegratorRun {
  std::string out;
  fdem::CsvTable consolidation, shear;
};

// The run of `packing` (a folder name of generated_packing, n grains, d3) with this
// integrator on `nprocs` ranks: in.biaxial to kIntegratorRunShearStrain, with a dump
// `planar.dump` of id z vz omegax omegay every output interval, restart files every 1000
// steps. Run once per test binary run; failures of the run are test failures.
const IntegratorRun& integrator_run(const std::string& packing, int n, const std::string& d3,
                                    const std::string& integrator, int nprocs);

// Two runs of one packing with different integrators (or ranks) start from the same
// sample: the same CSV columns, a shear of more than 10 rows, and at step 0 the same
// contacts and pressure (to 1e-9 relative: only round-off of the insertion differs).
void expect_same_start(const IntegratorRun& a, const IntegratorRun& b);

// Solid fraction relative to the packing's at the end of the consolidation: the grains'
// area is fixed, so φ/φ0 = 1/(1 − ε_v).
double consolidated_solid_fraction(const IntegratorRun& r);

// The largest and the mean |Δ(q/p)| between two shear curves, row by row: both shears
// start from a consolidated state on a multiple of the output interval and run at the
// same rate and time step, so row k is at the same axial strain in both.
struct CurveDifference {
  double max = 0.0, mean = 0.0;
};
CurveDifference compare_shear(const fdem::CsvTable& a, const fdem::CsvTable& b);

// The out-of-plane degrees of freedom (z, v_z, ω_x, ω_y) are exactly 0.0 for every
// sphere at every dump of the run's shear; `n_spheres` rows per dump.
void expect_planar(const IntegratorRun& r, std::size_t n_spheres);

// Resumes the run from its first shear restart file after step 0 (in.biaxial_resume) and
// returns the worst relative difference of any column from the uninterrupted run over
// `exact_steps` steps after the restart (0: every row equal); the resumed run must end at
// the same step and print `fdem/integrator: EXPECTED`.
double resumed_difference(const IntegratorRun& full, long exact_steps,
                          const std::string& expected_integrator);

}  // namespace fdem::test
