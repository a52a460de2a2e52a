#pragma once
// The batch runner's CSV handling (fdem_case, input_scripts/run_study.sh): the file a
// running fix fdem/csv is writing, the data rows of a run's CSV as text, and the merge of
// the shear curves of a case's attempts (a run resumed from a restart file continues the
// earlier attempt's curve).
#include <string>
#include <vector>

namespace fdem::study {

// fix fdem/csv writes NAME.part while running and renames it to NAME at the end: `path`
// if it is a non-empty file, else `path`.part if that is, else `path`.
std::string live_csv(const std::string& path);

// The rows of a CSV as written, with the column "step" of each row.
struct CsvRows {
  struct Row {
    std::string text;  // the line as written (without its newline)
    double step = 0;
    int line = 0;  // 1-based line number in `path`
  };
  std::string path;
  std::string header;  // the header line as written
  int header_line = 0;
  std::vector<Row> rows;
};

// Reads a CSV of numbers with a header naming a "step" column. '#' lines and blank lines
// are skipped. A last line without newline that does not parse (fewer fields, a cut
// number: the run was stopped while writing it) is dropped, as read_csv_columns() does.
// Throws std::runtime_error naming the file (and file:line) for a missing file, no header,
// no "step" column, a row whose field count differs from the header's or a field that is
// not a number.
CsvRows read_csv_rows(const std::string& path);

// The rows of the parts of one run, in order, as the text of one CSV: the header, then
// each part's rows; a row whose step is not beyond the last kept one first drops the kept
// rows from that step on (a run resumed from a restart file repeats the steps after it,
// whether it rewrote or appended). Every part must have the first part's header: throws
// naming the file:line of the differing header and both headers. Throws for no part and
// for what read_csv_rows() refuses.
std::string merge_csv_parts(const std::vector<std::string>& parts);

// merge_csv_parts() written to `out` atomically (temporary file, then rename). `out` may
// be one of the parts: every part is read before anything is written.
void merge_csv_files(const std::vector<std::string>& parts, const std::string& out);

// The parts of a case's shear curve (input_scripts/run_study.sh layout): every
// CASE/resume<k>/shear.csv (or its .part) that is not empty, k ascending, after the first
// attempt's CASE/run/shear.attempt1.csv if that exists. Empty if no attempt resumed.
std::vector<std::string> case_shear_parts(const std::string& case_dir);

// After a resumed run: keeps the first attempt's curve as CASE/run/shear.attempt1.csv
// (copied once from run/shear.csv, or from run/shear.csv.part if it was interrupted) and
// writes the merge of case_shear_parts() to CASE/run/shear.csv. Does nothing and returns
// false if no attempt resumed (run/shear.csv is then already the whole curve).
bool merge_case_attempts(const std::string& case_dir);

}  // namespace fdem::study
