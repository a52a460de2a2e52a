#pragma once
// The offline reducer: recomputes the in-run micromechanics from the per-step dumps
// (core/micro_dump.h) with the same compute_micromechanics() the plugin calls.
#include "core/micro_dump.h"
#include "core/micromechanics.h"

#include <cstdint>
#include <string>
#include <vector>

namespace fdem {

// Steps S for which both contacts.S.csv and grains.S.csv exist in `dir`, ascending.
// Throws std::runtime_error naming the file if a step has only one of its two files
// (a lost dump is an error, never skipped) or if `dir` is not a directory.
std::vector<std::int64_t> dump_steps(const std::string& dir);

struct ReducedStep {
  CellHeader cell;
  ContactList contacts;  // as dumped (canonical order), for the rose diagrams
  Micromechanics micro;
};

// Reads one step's pair of dumps; throws std::runtime_error "file:line: problem" if a
// file is missing, a row is malformed or not finite (core/micro_dump.h), the headers
// disagree (with each other or with the step of the file name), a body id repeats, a
// body's centre is outside the cell [0, lx) x [0, ly), a contact names a body absent
// from grains.S.csv, has body_p >= body_q (each contact once, from its lower body) or a
// normal that is not unit.
ReducedStep reduce_dump_step(const std::string& dir, std::int64_t step);

// Column names and values of one row of micro.csv: step,lx,ly,sxx,syy,sxy then
// micromechanics_columns().
std::vector<std::string> reduced_columns();
void append_reduced_row(std::string& csv, const ReducedStep& r);

// Per-grain table of one step: id,n_contacts,b,b_bounded,rotation (b NaN when undefined).
std::string per_grain_csv(const ReducedStep& r);
void write_per_grain_csv(const std::string& path, const ReducedStep& r);  // atomically

}  // namespace fdem
