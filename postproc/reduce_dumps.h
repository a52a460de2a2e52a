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
std::vector<std::int64_t> dump_steps(const std::string& dir);

struct ReducedStep {
  CellHeader cell;
  ContactList contacts;  // as dumped (canonical order), for the rose diagrams
  Micromechanics micro;
};

// Reads one step's pair of dumps; throws std::runtime_error if their headers disagree.
ReducedStep reduce_dump_step(const std::string& dir, std::int64_t step);

// Column names and values of one row of micro.csv: step,lx,ly,sxx,syy,sxy then
// micromechanics_columns().
std::vector<std::string> reduced_columns();
void append_reduced_row(std::string& csv, const ReducedStep& r);

// Per-grain table of one step: id,n_contacts,b,b_bounded,rotation (b NaN when undefined).
void write_per_grain_csv(const std::string& path, const ReducedStep& r);

}  // namespace fdem
