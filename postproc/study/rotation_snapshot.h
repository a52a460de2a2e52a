#pragma once
// The sheared sample as the grains' true contours, each coloured by its accumulated
// rotation since the start of shear: a PNG snapshot (gnuplot) and a ParaView time series
// (the grains and contacts of each dump, postproc/paraview/paraview_series.h, as fix
// fdem/vtk writes them during a run). Inputs: the packing folder (contours at insertion)
// and the dumps of fix fdem/dump (core/micro_dump.h).
//
// A body's current contour is R(angle − θ0)·(p − c0) + (x, y): fdem/insert gives body
// id+1 the packing orientation θ0 about its centroid c0 (fdem::placed_contour), and the
// dump gives the body's current angle and centroid.
#include "core/micro_dump.h"
#include "core/packing_reader.h"
#include "postproc/paraview/paraview_series.h"
#include "postproc/study/csv_columns.h"

#include <string>
#include <utility>
#include <vector>

namespace fdem::study {

struct PlacedGrain {
  Polygon contour;       // world coordinates (centroid inside the current cell)
  double rotation = 0;   // accumulated rotation since the start of shear (rad)
};

// Throws std::runtime_error naming the body id if the dump has a body the packing
// lacks (body id − 1 is the grain id).
std::vector<PlacedGrain> place_grains(const Packing& packing, const GrainDump& dump);

// gnuplot data: "x y rotation" per vertex, the polygon closed, blank line between grains.
std::string gnuplot_polygons(const std::vector<PlacedGrain>& grains);

// Grain dumps of a case: every grains.<step>.csv under CASE/run/dumps and
// CASE/resume*/dumps, sorted by step (later attempts win for a repeated step).
std::vector<std::pair<long long, std::string>> find_grain_dumps(const std::string& case_dir);

// The series' frame of a grain dump (no velocities) and, if given, its contact dump.
SeriesFrame dump_frame(const GrainDump& grains, const ContactDump* contacts);

// Writes CASE/paraview/grains.<step>.vtp for every grain dump and CASE/paraview/grains.pvd
// (time value = step), and when every grain dump has its contact dump (contacts.<step>.csv
// in the same folder, as fix fdem/dump writes them) CASE/paraview/contacts.<step>.vtp and
// contacts.pvd (postproc/paraview/paraview_series.h). Returns the number of dumps (0:
// nothing written).
std::size_t write_paraview_series(const std::string& case_dir);

// The snapshot's title: "LABEL, ε_a = 0.300 (step S)" with the axial strain of the row of
// step S in `shear` (a shear.csv with columns step and eps_a), else "LABEL, step S".
// gnuplot enhanced text.
std::string snapshot_title(const std::string& label, long long step, const CsvColumns* shear);

// PNG of the case's last grain dump via postproc/figures/snapshot_rotation.gp, titled by
// snapshot_title with CASE/run/shear.csv; false if the case has no grain dump. Throws if
// gnuplot fails.
bool render_rotation_snapshot(const std::string& case_dir, const std::string& label,
                              const std::string& scripts_dir, const std::string& png);

}  // namespace fdem::study
