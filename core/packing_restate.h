#pragma once
// A packing moved to a later state of a run: the grains of a packing folder at the poses
// of a grain dump of fix fdem/dump (core/micro_dump.h), in the dump's cell. Each grain is
// moved rigidly (its circles, and its contour if read, with it), so shapes, masses and
// inertias stay the packing's. Used to start a new run from a state of another one, e.g. the same
// consolidated sample with another integrator (bench/bench_plugin.sh DISC=1).
#include "core/micro_dump.h"
#include "core/packing_reader.h"

#include <string>
#include <vector>

namespace fdem {

// How deep circles of two grains of a restated packing may overlap, × the smallest
// grain's r0. The grains of a run's state touch, their circles overlapping by the contact
// overlaps (about 0.005 r0 in the study, docs/method.md), so the contour test of a
// generated packing (core/overlap_check.h find_overlaps) cannot apply; 20 times that
// still tells touching grains from grains placed onto each other (poses of another
// sample, or all at one point), which a run would start with forces of their full size.
constexpr double kMaxRestatedOverlap = 0.1;

// Dump body id = grain id + 1 (docs/formats.md). The body axes of fdem/insert are the grain
// frames, so the dump's angle is the new theta. `dump_path` is the dump's file and
// `dump_lines[k]` the line of dump.grains[k] in it (read_grain_dump's `lines`), for the
// messages. Throws std::runtime_error "dump_path:line: ..." naming the body for a dump
// body that is no grain of the packing or appears twice (both lines), a centre outside
// the cell, circles of two grains overlapping deeper than kMaxRestatedOverlap (both
// bodies and lines); "dump_path: ..." for a missing body (named) or a cell too small for
// the overlap test.
Packing restate_packing(const Packing& original, const GrainDump& dump, const std::string& dump_path,
                        const std::vector<std::size_t>& dump_lines);

}  // namespace fdem
