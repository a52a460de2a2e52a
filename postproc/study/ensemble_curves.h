#pragma once
// The mean curve of a group of cases (several seeds of one D3) with its standard error:
// every case's shear curve resampled onto a common ε_a grid (linear interpolation), then
// per grid point the mean and the standard error sd/√n over the cases that have a
// finite value there. The figures draw the mean with a ± one standard error band.
#include "postproc/study/csv_columns.h"
#include "postproc/study/study_case.h"

#include <string>
#include <vector>

namespace fdem::study {

// y(x) at the points `grid` by linear interpolation between the neighbouring samples
// (x increasing); NaN outside [x_first, x_last] or next to a NaN sample. O(n + m).
std::vector<double> resample(const std::vector<double>& x, const std::vector<double>& y,
                             const std::vector<double>& grid);

// Columns: eps_a, n (cases averaged), then for each of `columns` that every case has:
// COLUMN (mean) and COLUMN_se (standard error; NaN where fewer than 2 cases). The grid
// has `points` values evenly spaced over the ε_a range all cases cover
// [max of first ε_a, min of last ε_a]. Empty (no rows) for no cases.
CsvColumns mean_curves(const std::vector<const StudyCase*>& cases,
                       const std::vector<std::string>& columns, int points = 400);

// The curves written as CSV (header, then rows, NaN as "nan"), read by gnuplot.
std::string curves_csv(const CsvColumns& t);

}  // namespace fdem::study
