// The project's one CSV reader (core/csv_table.h): columns by header name, what is
// skipped and trimmed, the policies of CsvReadOptions, and errors that name the file, the
// line, the column and the value.
#include "core/csv_table.h"

#include "error_of.h"
#include "temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>

using namespace fdem;
using fdem::test::error_of;

namespace {

// `text` as the file t.csv of a folder of this test's own.
struct TempCsv {
  fdem::test::TempDir dir;
  std::string path;
  TempCsv(const std::string& tag, const std::string& text) : dir("csv_" + tag), path(dir / "t.csv") {
    std::ofstream(path, std::ios::binary) << text;
  }
};

// The policy of the solver's outputs: NaN allowed.
CsvReadOptions solver_output(bool drop_incomplete_last_line = false) { return {true, drop_incomplete_last_line}; }

}  // namespace

TEST(CsvTable, ColumnsByNameWhateverTheOrderAndExtraColumns) {
  const TempCsv f("names", "y,extra,x\n2,9,1\n4,9,3\n");
  const CsvTable t = read_csv_table(f.path, {}, {"x", "y"});
  EXPECT_EQ(t.path, f.path);
  EXPECT_EQ(t.header, (std::vector<std::string>{"y", "extra", "x"}));
  EXPECT_EQ(t.column("x"), 2u);
  EXPECT_TRUE(t.has("extra"));
  EXPECT_FALSE(t.has("z"));
  EXPECT_EQ(t.column_values("x"), (std::vector<double>{1, 3}));
  EXPECT_EQ(t.at(1, "y"), 4);
  EXPECT_EQ(t.lines, (std::vector<int>{2, 3}));
}

TEST(CsvTable, BlanksAndCarriageReturnsAreTrimmed) {
  const TempCsv f("blanks", " x ,\ty\r\n 1 , 2\t\r\n3,4\r\n");
  const CsvTable t = read_csv_table(f.path);
  EXPECT_EQ(t.header, (std::vector<std::string>{"x", "y"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0], (std::vector<double>{1, 2}));
  EXPECT_EQ(t.rows[1], (std::vector<double>{3, 4}));
}

TEST(CsvTable, CommentAndBlankLinesAreSkippedAndRowsKeepTheirLineNumbers) {
  const TempCsv f("skip", "# written by a test\n\nx,y\n1,2\n  \n  # a note\n3,4\n");
  const CsvTable t = read_csv_table(f.path);
  EXPECT_EQ(t.header, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.lines, (std::vector<int>{4, 7}));
}

TEST(CsvTable, WrongFieldCountNamesFileAndLine) {
  const TempCsv f("count", "x,y\n1,2\n3\n");
  EXPECT_EQ(error_of([&] { read_csv_table(f.path); }), f.path + ":3: 1 fields, header has 2");
  const TempCsv trailing("trailing", "x,y\n1,2,\n");  // "a,b," has three fields
  EXPECT_EQ(error_of([&] { read_csv_table(trailing.path); }), trailing.path + ":2: 3 fields, header has 2");
}

TEST(CsvTable, ANonNumberNamesColumnAndValue) {
  const TempCsv f("nan_text", "x,y\n1,2\n3,4.5abc\n");
  EXPECT_EQ(error_of([&] { read_csv_table(f.path); }),
            f.path + ":3: column 'y': '4.5abc' is not a finite number");
  EXPECT_EQ(error_of([&] { read_csv_table(f.path, solver_output()); }),
            f.path + ":3: column 'y': '4.5abc' is not a number");
}

TEST(CsvTable, NonFiniteValuesAreRefusedOrAcceptedByOption) {
  for (const char* v : {"nan", "inf", "-inf", "1e400"}) {
    const TempCsv f("non_finite", std::string("x,y\n1,") + v + "\n");
    EXPECT_EQ(error_of([&] { read_csv_table(f.path); }),
              f.path + ":2: column 'y': '" + v + "' is not a finite number");
    const CsvTable t = read_csv_table(f.path, solver_output());
    EXPECT_FALSE(std::isfinite(t.rows[0][1])) << v;
  }
}

TEST(CsvTable, WhatFromCharsDoesNotTakeStrtodDecides) {
  const TempCsv f("strtod", "x,y,z\n+1.5,0x10,-2e-3\n");
  const CsvTable t = read_csv_table(f.path);
  EXPECT_EQ(t.rows[0], (std::vector<double>{1.5, 16, -2e-3}));
}

TEST(CsvTable, AnEmptyFieldIsNaNOnlyWithNonFiniteAllowed) {
  const TempCsv f("empty", "x,y\n1,\n");
  EXPECT_EQ(error_of([&] { read_csv_table(f.path); }), f.path + ":2: column 'y': '' is not a finite number");
  const CsvTable t = read_csv_table(f.path, solver_output());
  EXPECT_EQ(t.rows[0][0], 1);
  EXPECT_TRUE(std::isnan(t.rows[0][1]));
}

TEST(CsvTable, IncompleteLastLineIsDroppedOnlyWithTheOption) {
  const TempCsv cut("cut", "x,y\n1,2\n3,4\n5,4.5e");
  EXPECT_EQ(error_of([&] { read_csv_table(cut.path); }), cut.path + ":4: column 'y': '4.5e' is not a finite number");
  EXPECT_EQ(read_csv_table(cut.path, solver_output(true)).rows.size(), 2u);
  CsvReadOptions finite_dropping;
  finite_dropping.drop_incomplete_last_line = true;
  EXPECT_EQ(read_csv_table(cut.path, finite_dropping).rows.size(), 2u);
  const TempCsv short_line("short_line", "x,y\n1,2\n3");
  EXPECT_EQ(read_csv_table(short_line.path, solver_output(true)).rows.size(), 1u);
  // A last line that parses is a row, newline or not; a bad line before the last is damage.
  const TempCsv whole("whole", "x,y\n1,2\n3,4");
  EXPECT_EQ(read_csv_table(whole.path, solver_output(true)).rows.size(), 2u);
  const TempCsv damaged("damaged", "x,y\n1\n3,4");
  EXPECT_EQ(error_of([&] { read_csv_table(damaged.path, solver_output(true)); }),
            damaged.path + ":2: 1 fields, header has 2");
}

TEST(CsvTable, MissingFileAndMissingHeaderAreNamed) {
  const fdem::test::TempDir dir("csv_missing");
  const std::string missing = dir / "no_such_file.csv";
  EXPECT_EQ(error_of([&] { read_csv_table(missing); }), missing + ": cannot open file");
  EXPECT_EQ(error_of([&] { read_text_file(missing); }), "cannot open " + missing);
  const TempCsv empty("no_header", "# only a comment\n\n");
  EXPECT_EQ(error_of([&] { read_csv_table(empty.path); }), empty.path + ": no header line");
}

TEST(CsvTable, MissingColumnNamesTheHeader) {
  const TempCsv f("missing_column", "x,y\n1,2\n");
  EXPECT_EQ(error_of([&] { read_csv_table(f.path, {}, {"x", "r"}); }),
            f.path + ":1: missing column 'r' in header 'x,y'");
  const CsvTable t = read_csv_table(f.path);
  EXPECT_EQ(error_of([&] { t.column("r"); }), f.path + ": missing column 'r' in header 'x,y'");
  EXPECT_EQ(error_of([&] { for_each_csv_row(f.path, {"r"}, {}, [](int, const std::vector<double>&) {}); }),
            f.path + ":1: missing column 'r' in header 'x,y'");
}

TEST(CsvTable, ErrorsKeepTheirParts) {
  const TempCsv f("parts", "x\nq\n");
  try {
    read_csv_table(f.path);
    FAIL() << "no exception";
  } catch (const CsvError& e) {
    EXPECT_EQ(e.file, f.path);
    EXPECT_EQ(e.line, 2);
    EXPECT_EQ(e.problem, "column 'x': 'q' is not a finite number");
  }
}

TEST(CsvRows, ASubsetOfColumnsInTheOrderAsked) {
  const TempCsv f("subset", "id,x,y,label\n0,1.5,2.5,7\n\n# skipped\n1,3.5,4.5,8\n");
  std::vector<int> lines;
  std::vector<std::vector<double>> rows;
  for_each_csv_row(f.path, {"y", "id"}, {}, [&](int line, const std::vector<double>& v) {
    lines.push_back(line);
    rows.push_back(v);
  });
  EXPECT_EQ(lines, (std::vector<int>{2, 5}));
  EXPECT_EQ(rows, (std::vector<std::vector<double>>{{2.5, 0}, {4.5, 1}}));
}

TEST(CsvRows, OnlyTheColumnsAskedAreParsedButEveryFieldIsCounted) {
  const TempCsv f("subset_text", "id,name\n0,first\n1\n");
  int seen = 0;
  EXPECT_EQ(error_of([&] { for_each_csv_row(f.path, {"id"}, {}, [&](int, const std::vector<double>&) { ++seen; }); }),
            f.path + ":3: 1 fields, header has 2");
  EXPECT_EQ(seen, 1);
}

TEST(CsvRows, WhatTheCallbackThrowsGoesThroughUnchanged) {
  const TempCsv f("callback", "id\n0\n");
  EXPECT_EQ(error_of([&] {
              for_each_csv_row(f.path, {"id"}, {}, [](int, const std::vector<double>&) {
                throw std::runtime_error("the caller's own check");
              });
            }),
            "the caller's own check");
}

TEST(CsvText, FieldsKeptAsTextByName) {
  const TempCsv f("text", "name, value\n# note\nd3_0.12 , 0.5\nd3_0.00,nan\n");
  const CsvTextTable t = read_csv_text(f.path);
  EXPECT_EQ(t.header, (std::vector<std::string>{"name", "value"}));
  EXPECT_EQ(t.rows, (std::vector<std::vector<std::string>>{{"d3_0.12", "0.5"}, {"d3_0.00", "nan"}}));
  EXPECT_EQ(t.lines, (std::vector<int>{3, 4}));
  EXPECT_EQ(t.column("value"), 1u);
  const TempCsv bad("text_bad", "name,value\nx\n");
  EXPECT_EQ(error_of([&] { read_csv_text(bad.path); }), bad.path + ":2: 1 fields, header has 2");
}

TEST(CsvPieces, LinesFieldsAndNumbers) {
  std::vector<std::string> lines;
  std::vector<bool> complete;
  for (CsvLineCursor c("a\r\n\nb\nc"); c.next();) {
    lines.emplace_back(c.line);
    complete.push_back(c.complete);
    EXPECT_EQ(c.line_no, static_cast<int>(lines.size()));
  }
  EXPECT_EQ(lines, (std::vector<std::string>{"a", "", "b", "c"}));
  EXPECT_EQ(complete, (std::vector<bool>{true, true, true, false}));
  EXPECT_EQ(split_csv_fields(" a ,b\t,\r"), (std::vector<std::string>{"a", "b", ""}));
  double v = 0;
  EXPECT_TRUE(parse_csv_number("2.5", v, false));
  EXPECT_EQ(v, 2.5);
  EXPECT_FALSE(parse_csv_number("2.5x", v, true));
  EXPECT_FALSE(parse_csv_number("nan", v, false));
  EXPECT_TRUE(parse_csv_number("nan", v, true));
  EXPECT_TRUE(std::isnan(v));
  EXPECT_FALSE(parse_csv_number("", v, false));
  EXPECT_TRUE(parse_csv_number("", v, true));
  EXPECT_TRUE(std::isnan(v));
}
