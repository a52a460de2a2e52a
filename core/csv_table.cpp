#include "core/csv_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <utility>

namespace fdem {

namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// By hand: find_first_not_of(" \t\r") searches the set for every character, a tenth of
// the time of reading a packing.
std::string_view trimmed(std::string_view s) {
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

// Split in place: the fields point into `line` (contours.csv of 2500 grains has 320k lines).
void split_into(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  for (std::size_t b = 0;;) {
    const std::size_t c = line.find(',', b);
    fields.push_back(trimmed(line.substr(b, c == std::string_view::npos ? std::string_view::npos : c - b)));
    if (c == std::string_view::npos) return;
    b = c + 1;
  }
}

// Read as many bytes as the file has, straight into the string, then on to the end, so
// that a pipe (no length) or a file a run is appending to reads as what is there.
std::optional<std::string> load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::error_code no_length;
  const std::uintmax_t length = std::filesystem::file_size(path, no_length);
  std::string text(no_length ? 0 : static_cast<std::size_t>(length), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  char block[1 << 16];
  while (in && (in.read(block, sizeof block) || in.gcount() > 0))
    text.append(block, static_cast<std::size_t>(in.gcount()));
  if (in.bad()) return std::nullopt;
  return text;
}

[[noreturn]] void missing_column(const std::string& path, int line, const std::string& name,
                                 const std::vector<std::string>& header) {
  throw CsvError(path, line, fmt::format("missing column '{}' in header '{}'", name, fmt::join(header, ",")));
}

std::string not_a_number(const std::string& column, std::string_view field, bool allow_non_finite) {
  return fmt::format("column '{}': '{}' is not a {}number", column, field, allow_non_finite ? "" : "finite ");
}

// The one loop over a CSV file: header(names, line) for the first line that is neither
// blank nor '#', then row(line, fields) for each later one whose field count is the
// header's. row() returns "" or what does not parse, which is the error "path:line: what"
// unless it is an incomplete last line that the options drop.
template <class Header, class Row>
void read_lines(const std::string& path, const CsvReadOptions& opt, Header header, Row row) {
  const std::optional<std::string> text = load(path);
  if (!text) throw CsvError(path, 0, "cannot open file");
  std::vector<std::string_view> fields;
  std::size_t n_columns = 0;
  bool have_header = false;
  for (CsvLineCursor c(*text); c.next();) {
    const std::string_view line = trimmed(c.line);
    if (line.empty() || line.front() == '#') continue;
    split_into(line, fields);
    if (!have_header) {
      have_header = true;
      n_columns = fields.size();
      header(std::vector<std::string>(fields.begin(), fields.end()), c.line_no);
      continue;
    }
    const std::string problem = fields.size() != n_columns
                                    ? fmt::format("{} fields, header has {}", fields.size(), n_columns)
                                    : row(c.line_no, fields);
    if (problem.empty()) continue;
    if (!c.complete && opt.drop_incomplete_last_line) return;  // the run is still appending this line
    throw CsvError(path, c.line_no, problem);
  }
  if (!have_header) throw CsvError(path, 0, "no header line");
}

}  // namespace

CsvError::CsvError(std::string f, int l, std::string what)
    : std::runtime_error(l > 0 ? fmt::format("{}:{}: {}", f, l, what) : fmt::format("{}: {}", f, what)),
      file(std::move(f)), line(l), problem(std::move(what)) {}

bool CsvFile::has(const std::string& name) const {
  return std::find(header.begin(), header.end(), name) != header.end();
}

std::size_t CsvFile::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) missing_column(path, 0, name, header);
  return static_cast<std::size_t>(it - header.begin());
}

std::vector<double> CsvTable::column_values(const std::string& name) const {
  const std::size_t k = column(name);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r[k]);
  return out;
}

CsvTable read_csv_table(const std::string& path, const CsvReadOptions& opt,
                        const std::vector<std::string>& required) {
  CsvTable t;
  t.path = path;
  read_lines(
      path, opt,
      [&](std::vector<std::string> names, int line) {
        t.header = std::move(names);
        for (const std::string& r : required)
          if (!t.has(r)) missing_column(path, line, r, t.header);
      },
      [&](int line, const std::vector<std::string_view>& fields) {
        std::vector<double> values(fields.size());
        for (std::size_t k = 0; k < fields.size(); ++k)
          if (!parse_csv_number(fields[k], values[k], opt.allow_non_finite))
            return not_a_number(t.header[k], fields[k], opt.allow_non_finite);
        t.rows.push_back(std::move(values));
        t.lines.push_back(line);
        return std::string();
      });
  return t;
}

CsvTextTable read_csv_text(const std::string& path, const CsvReadOptions& opt) {
  CsvTextTable t;
  t.path = path;
  read_lines(
      path, opt, [&](std::vector<std::string> names, int) { t.header = std::move(names); },
      [&](int line, const std::vector<std::string_view>& fields) {
        t.rows.emplace_back(fields.begin(), fields.end());
        t.lines.push_back(line);
        return std::string();
      });
  return t;
}

void for_each_csv_row(const std::string& path, const std::vector<std::string>& columns,
                      const CsvReadOptions& opt,
                      const std::function<void(int line, const std::vector<double>& values)>& row) {
  std::vector<std::size_t> index;
  std::vector<double> values(columns.size());
  read_lines(
      path, opt,
      [&](const std::vector<std::string>& names, int line) {
        for (const std::string& c : columns) {
          const auto it = std::find(names.begin(), names.end(), c);
          if (it == names.end()) missing_column(path, line, c, names);
          index.push_back(static_cast<std::size_t>(it - names.begin()));
        }
      },
      [&](int line, const std::vector<std::string_view>& fields) {
        for (std::size_t j = 0; j < index.size(); ++j)
          if (!parse_csv_number(fields[index[j]], values[j], opt.allow_non_finite))
            return not_a_number(columns[j], fields[index[j]], opt.allow_non_finite);
        row(line, values);
        return std::string();
      });
}

std::string read_text_file(const std::string& path) {
  std::optional<std::string> text = load(path);
  if (!text) throw std::runtime_error(fmt::format("cannot open {}", path));
  return std::move(*text);
}

bool CsvLineCursor::next() {
  if (pos_ >= text_.size()) return false;
  const std::size_t nl = text_.find('\n', pos_);
  complete = nl != std::string_view::npos;
  line = text_.substr(pos_, complete ? nl - pos_ : std::string_view::npos);
  pos_ = complete ? nl + 1 : text_.size();
  ++line_no;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return true;
}

std::vector<std::string> split_csv_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  split_into(line, fields);
  return {fields.begin(), fields.end()};
}

bool parse_csv_number(std::string_view field, double& value, bool allow_non_finite) {
  if (field.empty()) {
    value = std::numeric_limits<double>::quiet_NaN();
    return allow_non_finite;
  }
  const char* const end = field.data() + field.size();
  const auto [stop, ec] = std::from_chars(field.data(), end, value);
  if (ec == std::errc() && stop == end && (allow_non_finite || std::isfinite(value))) return true;
  // What from_chars does not take (a leading '+', hex, a value out of range) strtod may:
  // its verdict counts. Out of range is refused only where a number must be finite.
  const std::string copy(field);
  char* copy_end = nullptr;
  errno = 0;
  value = std::strtod(copy.c_str(), &copy_end);
  if (copy_end != copy.c_str() + copy.size()) return false;
  return allow_non_finite || (errno != ERANGE && std::isfinite(value));
}

}  // namespace fdem
