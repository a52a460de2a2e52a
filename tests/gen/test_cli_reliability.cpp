// "Nothing lost, nothing wrong accepted" (docs/reliability.md), fourier_gen side:
// outputs never replace a FIFO, device or folder; closed contours; truncated images;
// clear refusals of non-physical or unknown input. Everything happens in a temporary
// folder (never on the machine's /dev); every command runs under `timeout` so a
// regression shows as a failure, not as a hung test.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <fmt/format.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>

#include "core/fourier_contour.h"
#include "core/csv_table.h"
#include "fourier_gen/csv_io.h"
#include "fourier_gen/grain_files.h"
#include "fourier_gen/odec.h"
#include "packing_fixture.h"

using namespace fdem;
using fdem::test::slurp;
using fdem::test::write_text;
using fdem::test::TempDir;

namespace {

namespace fs = std::filesystem;

// Exit status of fourier_gen `args` (124: killed by the timeout), output in `out`.
int run(const std::string& args, std::string& out, const TempDir& t) {
  return fdem::test::run_fourier_gen(args, out, t, 60);
}

bool is_fifo(const std::string& p) {
  struct stat st {};
  return lstat(p.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

// A binary PGM with one bright disc of radius r pixels (a grain).
std::string disc_pgm(int w, int h, double r, const std::string& comment = "") {
  std::string img = "P5\n" + comment + fmt::format("{} {}\n255\n", w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      img += static_cast<char>(std::hypot(i - w / 2.0, j - h / 2.0) < r ? 255 : 0);
  return img;
}

}  // namespace

// Item 3: every subcommand that writes refuses an existing FIFO, or a symbolic link to
// one, as its output, names it, and leaves it a FIFO (it used to become a regular file).
TEST(CliOutputs, EverySubcommandRefusesAFifoOrALinkToOne) {
  TempDir t("out_fifo");
  std::string out;
  ASSERT_EQ(run("shape --d3 0.12 --seed 3 --out " + (t / "g.csv"), out, t), 0) << out;
  ASSERT_EQ(run("pack --n 30 --d3 0.12 --seed 2 --out " + (t / "pk"), out, t), 0) << out;
  write_text(t / "disc.pgm", disc_pgm(120, 120, 40));
  ASSERT_EQ(mkfifo((t / "fifo").c_str(), 0644), 0);
  fs::create_symlink(t / "fifo", t / "link");
  ASSERT_EQ(mkfifo((t / "tpl.spheres").c_str(), 0644), 0);
  const std::string g = t / "g.csv";
  for (const std::string target : {"fifo", "link"}) {
    const std::string f = t / target;
    for (const std::string& cmd : std::vector<std::string>{
             "shape --d3 0.12 --out " + f,
             "cluster --in " + g + " --out " + f,
             "cluster --in " + g + " --report " + f,
             "cluster --in " + g + " --library " + f,
             "analyze --in " + g + " --out " + f,
             "analyze --in " + g + " --spectrum-out " + f,
             "analyze --image " + (t / "disc.pgm") + " --grains " + f,
             "check " + (t / "pk") + " --json " + f,
             "figure --out-dir " + f,
             "pack --n 20 --d3 0.12 --out " + f,
             "pack --n 20 --d3 0.12 --force --out " + f,
         }) {
      EXPECT_NE(run(cmd, out, t), 0) << cmd;
      EXPECT_NE(out.find(f), std::string::npos) << cmd << "\n" << out;
      EXPECT_TRUE(is_fifo(t / "fifo")) << cmd;
      EXPECT_TRUE(fs::is_symlink(t / "link")) << cmd;
    }
  }
  EXPECT_NE(run("cluster --in " + g + " --liggghts " + (t / "tpl"), out, t), 0);
  EXPECT_NE(out.find(t / "tpl.spheres"), std::string::npos) << out;
  EXPECT_TRUE(is_fifo(t / "tpl.spheres"));
  EXPECT_FALSE(fs::exists(t / "tpl.fix"));
  // figure: a FIFO in place of one of its files inside the folder.
  fs::create_directory(t / "fig");
  ASSERT_EQ(mkfifo((t / "fig/figure2.png").c_str(), 0644), 0);
  EXPECT_NE(run("figure --out-dir " + (t / "fig"), out, t), 0);
  EXPECT_NE(out.find("figure2.png"), std::string::npos) << out;
  EXPECT_TRUE(is_fifo(t / "fig/figure2.png"));
  // A folder in place of the output file is refused the same way.
  fs::create_directory(t / "adir");
  EXPECT_NE(run("shape --d3 0.12 --out " + (t / "adir"), out, t), 0);
  EXPECT_NE(out.find("is a folder"), std::string::npos) << out;
  EXPECT_TRUE(fs::is_directory(t / "adir"));
}

// Item 5: a contour whose last row repeats the first gave one circle of radius 2 r0
// centred on the boundary, exit 0. The duplicate is dropped: same circles as the open
// contour; a repeated vertex elsewhere is refused with its lines.
TEST(CliCluster, ClosedContourIsReadAsTheOpenOne) {
  TempDir t("closed");
  std::string out;
  ASSERT_EQ(run("shape --d3 0.06 --seed 3 --out " + (t / "open.csv"), out, t), 0) << out;
  const std::string open = slurp(t / "open.csv");
  const std::string first_row = open.substr(4, open.find('\n', 4) - 4 + 1);
  write_text(t / "closed.csv", open + first_row);
  ASSERT_EQ(run("cluster --in " + (t / "open.csv") + " --out " + (t / "c_open.csv"), out, t), 0) << out;
  ASSERT_EQ(run("cluster --in " + (t / "closed.csv") + " --out " + (t / "c_closed.csv") + " --report " +
                    (t / "r.csv"), out, t), 0) << out;
  EXPECT_EQ(slurp(t / "c_closed.csv"), slurp(t / "c_open.csv"));
  const CsvTable r = read_csv_table(t / "r.csv", {}, {"outside_area", "max_protrusion_r0"});
  EXPECT_EQ(r.rows[0][r.column("outside_area")], 0.0);
  EXPECT_EQ(read_contour_csv(t / "closed.csv").size(), 128u);
  // The same file with CRLF line ends (a spreadsheet's export).
  std::string crlf;
  for (char ch : open + first_row) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
  write_text(t / "crlf.csv", crlf);
  ASSERT_EQ(run("cluster --in " + (t / "crlf.csv") + " --out " + (t / "c_crlf.csv"), out, t), 0) << out;
  EXPECT_EQ(slurp(t / "c_crlf.csv"), slurp(t / "c_open.csv"));
  for (const Circle& c : read_circles_csv(t / "c_closed.csv")) EXPECT_LT(c.r, 0.0065);

  // A vertex repeated inside the list: refused with both line numbers.
  std::string dup = open;
  const std::size_t third = dup.find('\n', dup.find('\n', 4) + 1) + 1;  // start of line 4
  const std::string line3 = dup.substr(dup.find('\n', 4) + 1, third - dup.find('\n', 4) - 1);
  dup.insert(third, line3);
  write_text(t / "dup.csv", dup);
  EXPECT_NE(run("cluster --in " + (t / "dup.csv") + " --out " + (t / "c_dup.csv"), out, t), 0);
  EXPECT_NE(out.find("dup.csv:4: vertex"), std::string::npos) << out;
  EXPECT_NE(out.find("line 3"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "c_dup.csv"));
}

// Item 5, the library side: ODEC refuses a zero-length edge, and a cluster whose quality
// report says circles leave the contour is refused (the bug's own output: one circle of
// radius 2 r0 centred on the boundary).
TEST(Odec, RefusesZeroLengthEdgesAndCirclesOutsideTheContour) {
  SpectrumLaw law;
  law.d3 = 0.06;
  std::mt19937_64 rng(3);
  Polygon p = grain_contour(random_grain_shape(spectrum_from_law(law), rng), 0.0065);
  Polygon closed = p;
  closed.push_back(p.front());
  try {
    odec_cluster(closed, 0.0065);
    FAIL() << "a zero-length edge was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("zero-length edge"), std::string::npos) << e.what();
  }
  const OdecQuality bad = odec_quality(p, 0.0065, {{p.front(), 2 * 0.0065}});
  EXPECT_GT(bad.outside_area, 1.0);
  try {
    require_circles_inside(bad, "grain.csv");
    FAIL() << "circles outside the contour were accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("grain.csv: the ODEC circles leave the contour"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(require_circles_inside(odec_quality(p, 0.0065, odec_cluster(p, 0.0065)), "grain.csv"));
}

// Item 6: truncated or corrupt images made analyze --image hang (PGM) or crash (PNG).
TEST(CliAnalyze, TruncatedOrCorruptImagesAreRefusedQuickly) {
  TempDir t("images");
  std::string out;
  const std::string good = disc_pgm(120, 120, 40, "# a comment\n");
  const std::vector<std::pair<std::string, std::string>> bad{
      {"magic_only.pgm", "P5\n"},
      {"zero.pgm", "P5\n0 0\n255\n"},
      {"no_maxval.pgm", "P5\n12 12\n"},
      {"big_maxval.pgm", "P5\n2 2\n65535\n\1\2\3\4\5\6\7\10"},
      {"short_data.pgm", good.substr(0, good.size() - 100)},
      {"ascii_short.pgm", "P2\n2 2\n255\n0 0 0\n"},  // ASCII PGM is read (test_own_grains.cpp): cut short
      {"empty.pgm", ""},
      {"signature.png", "\x89PNG\r\n\x1a\n"},
      {"text.png", "not a png"},
  };
  for (const auto& [name, bytes] : bad) {
    write_text(t / name, bytes);
    const int rc = run("analyze --image " + (t / name) + " --out " + (t / "m.csv"), out, t);
    EXPECT_EQ(rc, 1) << name << " (124 = hung, 139 = crashed)\n" << out;
    // "FILE: ", or "FILE:LINE: " for ASCII PGM
    EXPECT_NE(out.find(t / name + (name == "ascii_short.pgm" ? ":3: " : ": ")), std::string::npos) << name << "\n" << out;
    EXPECT_FALSE(fs::exists(t / "m.csv")) << name;
  }
  // A PNG cut short inside its image data, and one whose data is not zlib (correct CRCs).
  write_text(t / "good.pgm", good);
  ASSERT_EQ(run("analyze --image " + (t / "good.pgm") + " --grains " + (t / "each.csv"), out, t), 0) << out;
  EXPECT_EQ(read_csv_table(t / "each.csv").rows.size(), 1u);
  auto chunk = [](const std::string& type, const std::string& data) {
    auto be = [](std::uint32_t v) {
      return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
    };
    std::uint32_t c = 0xffffffffu;
    for (unsigned char ch : type + data) {
      c ^= ch;
      for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return be(static_cast<std::uint32_t>(data.size())) + type + data + be(c ^ 0xffffffffu);
  };
  const std::string sig("\x89PNG\r\n\x1a\n", 8);
  const std::string ihdr = chunk("IHDR", std::string("\0\0\0\x40\0\0\0\x40\x08\0\0\0\0", 13));
  write_text(t / "garbage.png", sig + ihdr + chunk("IDAT", "not zlib data") + chunk("IEND", ""));
  write_text(t / "cut.png", sig + ihdr + chunk("IDAT", std::string(40, 'x')).substr(0, 30));
  write_text(t / "no_iend.png", sig + ihdr);
  for (const char* name : {"garbage.png", "cut.png", "no_iend.png"}) {
    EXPECT_EQ(run("analyze --image " + (t / name) + " --out " + (t / "m.csv"), out, t), 1) << name << "\n" << out;
    EXPECT_NE(out.find(t / name + ": "), std::string::npos) << name << "\n" << out;
  }
}

// Found by tests/fuzz/run.sh: a PGM whose comment ends with a CR alone (a file with CR
// line ends) passed the header check, and vtkPNMReader, which skips a comment up to the
// next LF, read on to the end of the file and looped forever. The check now reads the
// header as VTK does: a comment runs to the next LF, and CR LF after maxval is one
// separator (the pixel count is checked from the byte VTK starts at).
TEST(CliAnalyze, PgmHeaderIsReadAsVtkReadsIt) {
  TempDir t("pgm_header");
  std::string out;
  std::string pixels = disc_pgm(120, 120, 40);
  pixels = pixels.substr(pixels.size() - 120 * 120);
  write_text(t / "cr.pgm", "P5\r# CR line ends\r120 120\r255\r" + pixels);
  EXPECT_EQ(run("analyze --image " + (t / "cr.pgm") + " --out " + (t / "m.csv"), out, t), 1) << "124 = hung\n" << out;
  EXPECT_NE(out.find(t / "cr.pgm" + ": header: the comment at byte 3 has no line end (LF)"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "m.csv"));
  // CR LF line ends are read; one pixel short of what VTK reads after "255\r\n" is refused.
  write_text(t / "crlf.pgm", "P5\r\n# CR LF line ends\r\n120 120\r\n255\r\n" + pixels);
  EXPECT_EQ(run("analyze --image " + (t / "crlf.pgm") + " --grains " + (t / "each.csv"), out, t), 0) << out;
  EXPECT_EQ(read_csv_table(t / "each.csv").rows.size(), 1u);
  write_text(t / "short.pgm", "P5\r\n120 120\r\n255\r\n" + pixels.substr(1));
  EXPECT_EQ(run("analyze --image " + (t / "short.pgm") + " --out " + (t / "m.csv"), out, t), 1) << out;
  EXPECT_NE(out.find("truncated: 120 x 120 pixels need 14400 bytes of data, the file has 14399"), std::string::npos) << out;
}

// Found by tests/fuzz/run.sh: a PNG with a second IHDR after its image data passed the
// check (libpng's simplified API stops at the image data) and crashed vtkPNGReader at
// png_read_end (SIGSEGV: its libpng error handler jumps into a function that has
// returned). The check now decodes with exactly the reader's libpng calls.
TEST(CliAnalyze, PngIsDecodedAsVtkDecodesIt) {
  TempDir t("png_decode");
  std::string out;
  vtkNew<vtkImageData> img;
  img->SetDimensions(120, 120, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  for (int j = 0; j < 120; ++j)
    for (int i = 0; i < 120; ++i)
      *static_cast<unsigned char*>(img->GetScalarPointer(i, j, 0)) = std::hypot(i - 60.0, j - 60.0) < 40 ? 255 : 0;
  vtkNew<vtkPNGWriter> w;
  w->SetFileName((t / "disc.png").c_str());
  w->SetInputData(img);
  w->Write();
  ASSERT_EQ(run("analyze --image " + (t / "disc.png") + " --grains " + (t / "each.csv"), out, t), 0) << out;
  EXPECT_EQ(read_csv_table(t / "each.csv").rows.size(), 1u);
  // The same file with its IHDR chunk (bytes 8..32, CRC included) copied before IEND.
  const std::string png = slurp(t / "disc.png");
  ASSERT_EQ(png.compare(png.size() - 12, 12, std::string("\0\0\0\0IEND\xae\x42\x60\x82", 12)), 0);
  write_text(t / "ihdr_after_idat.png", png.substr(0, png.size() - 12) + png.substr(8, 25) + png.substr(png.size() - 12));
  EXPECT_EQ(run("analyze --image " + (t / "ihdr_after_idat.png") + " --out " + (t / "m.csv"), out, t), 1)
      << "139 = crashed\n" << out;
  EXPECT_NE(out.find(t / "ihdr_after_idat.png" + ": corrupt PNG: IHDR: out of place"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "m.csv"));
}

// Item 11: clear messages instead of a 310-digit range, std::bad_alloc, "A subcommand
// is required" and "self-intersects".
TEST(CliMessages, NonPhysicalAndUnknownInputIsNamed) {
  TempDir t("messages");
  std::string out;
  EXPECT_NE(run("shape --d3 0.1 --r0 0 --out " + (t / "x.csv"), out, t), 0);
  EXPECT_NE(out.find("--r0: 0 m is not a physical length"), std::string::npos) << out;
  EXPECT_LT(out.size(), 300u) << out;
  EXPECT_NE(run("pack --n 1000000000 --d3 0.1 --out " + (t / "p"), out, t), 0);
  EXPECT_NE(out.find("--n: 1000000000 is outside 1..100000"), std::string::npos) << out;
  EXPECT_EQ(out.find("bad_alloc"), std::string::npos) << out;
  EXPECT_NE(run("cluster --d3 0.1 --count 100000000", out, t), 0);
  EXPECT_NE(out.find("outside 1..100000"), std::string::npos) << out;
  EXPECT_NE(run("shapes --d3 0.1", out, t), 0);
  EXPECT_NE(out.find("unknown subcommand 'shapes'"), std::string::npos) << out;
  EXPECT_NE(out.find("shape, analyze, cluster, figure, pack, check"), std::string::npos) << out;
  EXPECT_NE(run("", out, t), 0);
  EXPECT_NE(out.find("shape, analyze, cluster, figure, pack, check"), std::string::npos) << out;

  ASSERT_EQ(run("shape --d3 0.12 --seed 3 --out " + (t / "g.csv"), out, t), 0) << out;
  const CsvTable g = read_csv_table(t / "g.csv");
  std::vector<std::vector<double>> huge = g.rows;
  for (auto& row : huge)
    for (double& v : row) v *= 1e200;
  write_csv(t / "huge.csv", g.header, huge);
  EXPECT_NE(run("cluster --in " + (t / "huge.csv") + " --out " + (t / "c.csv"), out, t), 0);
  EXPECT_NE(out.find("huge.csv:2: x = " + fmt::format("{}", huge[0][0])), std::string::npos) << out;
  EXPECT_NE(out.find("physical range"), std::string::npos) << out;
  EXPECT_EQ(out.find("self-intersects"), std::string::npos) << out;
  EXPECT_NE(run("analyze --in " + (t / "huge.csv"), out, t), 0);
  EXPECT_NE(out.find("huge.csv:2:"), std::string::npos) << out;

  // A spectrum file giving a mode twice names both lines.
  write_text(t / "twice.txt", "3 0.1\n5 0.02\n3 0.2\n");
  EXPECT_NE(run("shape --spectrum " + (t / "twice.txt") + " --out " + (t / "s.csv"), out, t), 0);
  EXPECT_NE(out.find("twice.txt:3: mode n = 3 given twice"), std::string::npos) << out;
  EXPECT_NE(out.find("line 1"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "s.csv"));
}

// Item 11: a missing parent folder is refused, naming it, by shape and pack alike
// (pack used to create it).
TEST(CliOutputs, MissingParentFolderIsRefusedByShapeAndPackAlike) {
  TempDir t("parent");
  std::string out;
  EXPECT_NE(run("shape --d3 0.1 --out " + (t / "missing/g.csv"), out, t), 0);
  EXPECT_NE(out.find(t / "missing" + ": folder does not exist"), std::string::npos) << out;
  EXPECT_NE(run("pack --n 20 --d3 0.1 --out " + (t / "missing/p"), out, t), 0);
  EXPECT_NE(out.find(t / "missing" + ": folder does not exist"), std::string::npos) << out;
  EXPECT_NE(run("figure --out-dir " + (t / "missing/fig"), out, t), 0);
  EXPECT_NE(out.find(t / "missing" + ": folder does not exist"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(t / "missing"));
}
