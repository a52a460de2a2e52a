#pragma once
// A numeric CSV read column by column, columns found by header name, so that the study
// keeps working when other stages append columns (columns are added, never renamed:
// docs/formats.md "Conventions of every file").
#include <string>
#include <vector>

namespace fdem::study {

struct CsvColumns {
  std::string path;                        // for error messages
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  // values[j] = column names[j]

  bool has(const std::string& name) const;
  // Throws std::runtime_error naming the file and column if it is absent.
  const std::vector<double>& col(const std::string& name) const;
  std::size_t rows() const { return values.empty() ? 0 : values.front().size(); }
};

// Header line, then rows of numbers ("nan"/"inf" allowed, empty field = NaN).
// Throws naming file:line and the field for a malformed number or a wrong field count.
// A last line without newline that is incomplete (a file still being written by a run)
// is dropped rather than rejected.
CsvColumns read_csv_columns(const std::string& path);

// The whole file at `path`; std::runtime_error "cannot open PATH" if it cannot be read.
std::string read_text_file(const std::string& path);

// The lines of a text one at a time, numbered from 1, without their '\n' and a trailing
// '\r'. `complete` is false for a last line that has no '\n': a file a run is still
// appending to, whose last line a reader drops instead of rejecting.
//     for (CsvLineCursor c(text); c.next();) use(c.line_no, c.line, c.complete);
class CsvLineCursor {
 public:
  explicit CsvLineCursor(const std::string& text) : text_(text) {}
  bool next();
  std::string line;
  int line_no = 0;
  bool complete = true;

 private:
  const std::string& text_;
  std::size_t pos_ = 0;
};

// The fields of one CSV line, split at commas, blanks and '\r' around each trimmed.
std::vector<std::string> split_csv_fields(const std::string& line);

// A field as a number: strtod over the whole field, an empty field is NaN. False if the
// field is not a number.
bool parse_csv_number(const std::string& field, double& value);

}  // namespace fdem::study
