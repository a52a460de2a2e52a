#pragma once
// The one reader of the project's numeric CSV files (docs/formats.md "Conventions of
// every file"): a header line of column names, then rows of numbers separated by commas;
// blanks around a field are ignored, '#' lines and blank lines are skipped. Columns are
// found by header name, never by position, so that a stage may append columns.
//
// Every stage reads through here: the packing reader (core), fourier_gen, the
// postprocessor and the study runner, the tests. What differs between them is a policy,
// not a parser: CsvReadOptions.
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fdem {

struct CsvReadOptions {
  // false: every field must be a finite number ("file:line: column 'c': 'x' is not a
  // finite number"). true: "nan", "inf" and an empty field (read as NaN) are accepted,
  // as in the solver's output, where a quantity may be undefined at a step ("... is not
  // a number" for the others).
  bool allow_non_finite = false;
  // A last line without '\n' that does not parse (a file a run is still appending to) is
  // dropped instead of rejected.
  bool drop_incomplete_last_line = false;
};

// What the reader throws: what() is "file:line: problem", or "file: problem" when the
// problem is the whole file's (line 0). The parts are kept for callers that list
// problems (check_packing) or pass them on as their own error (PackingError).
struct CsvError : std::runtime_error {
  CsvError(std::string file, int line, std::string problem);
  std::string file;
  int line = 0;
  std::string problem;
};

// What every table read from a file has, whatever its cells are.
struct CsvFile {
  std::string path;                        // for messages
  std::vector<std::string> header;
  std::vector<int> lines;                  // the file's line number of each row (1-based)

  bool has(const std::string& name) const;
  // Index of a column; throws CsvError "PATH: missing column 'NAME' in header 'a,b'".
  std::size_t column(const std::string& name) const;
};

struct CsvTable : CsvFile {
  std::vector<std::vector<double>> rows;   // each row has header.size() values

  // The values of a column, top to bottom (same error as column()).
  std::vector<double> column_values(const std::string& name) const;
  double at(std::size_t row, const std::string& name) const { return rows[row][column(name)]; }
};

// A table whose cells are kept as text, for the files that mix names with numbers (a
// study summary, a sweep's table): parse_csv_number() the cells that are numbers.
struct CsvTextTable : CsvFile {
  std::vector<std::vector<std::string>> rows;  // each row has header.size() fields
};

// Reads the whole file. Throws CsvError naming "path:line" and the value for a missing or
// unreadable file, a file without a header, a missing `required` column, a row whose
// field count differs from the header's, or a field that is not a number (see
// CsvReadOptions).
CsvTable read_csv_table(const std::string& path, const CsvReadOptions& opt = {},
                        const std::vector<std::string>& required = {});

// The same rules, the fields kept as text: only a field count that differs from the
// header's is an error (allow_non_finite does not apply).
CsvTextTable read_csv_text(const std::string& path, const CsvReadOptions& opt = {});

// The same rules over a large file without building the table: for every data row,
// row(line, values) with the values of `columns` in the order asked (contours.csv of 2500
// grains has 320k lines). Only those columns are parsed. Missing columns are an error
// naming the header. What row() throws goes through unchanged.
void for_each_csv_row(const std::string& path, const std::vector<std::string>& columns,
                      const CsvReadOptions& opt,
                      const std::function<void(int line, const std::vector<double>& values)>& row);

// The pieces, for readers of other line formats built from the same rules.

// The whole file; std::runtime_error "cannot open PATH" if it cannot be read.
std::string read_text_file(const std::string& path);

// The lines of a text one at a time, numbered from 1, without their '\n' and a trailing
// '\r'. `complete` is false for a last line that has no '\n'. `line` points into the
// text, which must outlive the cursor.
//     for (CsvLineCursor c(text); c.next();) use(c.line_no, c.line, c.complete);
class CsvLineCursor {
 public:
  explicit CsvLineCursor(std::string_view text) : text_(text) {}
  bool next();
  std::string_view line;
  int line_no = 0;
  bool complete = true;

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

// The fields of one line split at commas, blanks and '\r' around each trimmed; "a,b,"
// has three fields, the last empty.
std::vector<std::string> split_csv_fields(std::string_view line);

// A field as a number over the whole field. With allow_non_finite, "nan"/"inf" are taken
// and an empty field is NaN; without, only finite numbers are. False if not a number.
bool parse_csv_number(std::string_view field, double& value, bool allow_non_finite);

}  // namespace fdem
