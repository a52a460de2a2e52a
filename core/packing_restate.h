#pragma once
// A packing moved to a later state of a run: the grains of a packing folder at the poses
// of a grain dump of fix fdem/dump (core/micro_dump.h), in the dump's cell. Each grain is
// moved rigidly (its circles, and its contour if read, with it), so shapes, masses and
// inertias stay the packing's. Used to start a new run from a state of another one, e.g. the same
// consolidated sample with another integrator (bench/bench_plugin.sh DISC=1).
#include "core/micro_dump.h"
#include "core/packing_reader.h"

namespace fdem {

// Dump body id = grain id + 1 (docs/formats.md). The body axes of fdem/insert are the grain
// frames, so the dump's angle is the new theta. Throws std::runtime_error naming the grain
// for a grain the dump lacks, a dump body that is no grain, or a centre outside the cell.
Packing restate_packing(const Packing& original, const GrainDump& state);

}  // namespace fdem
