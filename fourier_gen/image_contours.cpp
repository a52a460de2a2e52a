#include "fourier_gen/image_contours.h"

#include "core/polygon.h"

#include "fourier_gen/limits.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <png.h>
#include <vtkCellArray.h>
#include <vtkContourFilter.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageReader2.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNMReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStripper.h>

namespace fdem {

namespace {

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open image file", path));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The first n bytes (fewer for a shorter file).
std::string file_bytes_head(const std::string& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open image file", path));
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

[[noreturn]] void bad_image(const std::string& path, const std::string& what) {
  throw std::runtime_error(fmt::format("{}: {}", path, what));
}

void check_pixel_count(const std::string& path, double w, double h) {
  if (w * h > limits::kMaxImagePixels)
    bad_image(path, fmt::format("{} x {} pixels exceed the limit of {:g} pixels", w, h, limits::kMaxImagePixels));
}

// Binary PGM (P5) / PPM (P6): magic, width, height > 0, maxval 1..255, comments between
// fields, one whitespace after maxval, then width·height·channels bytes. VTK's reader
// loops forever on a header cut short, so nothing reaches it unchecked. The header is
// read as vtkPNMReader reads it: a comment runs to the next LF (a comment ended by a CR
// alone made VTK read on to the end of the file and hang: tests/fuzz), and a CR LF after
// maxval is one separator.
void check_pnm(const std::string& path, const std::string& b) {
  if (b.size() < 2 || b[0] != 'P' || (b[1] != '5' && b[1] != '6')) {
    const std::string magic = b.substr(0, std::min<std::size_t>(2, b.size()));
    bad_image(path, fmt::format("not a PGM/PPM: magic number '{}' (need P2, P5 or P6; ASCII PPM P3 and "
                                "bitmaps are not read)", magic));
  }
  std::size_t at = 2;
  auto field = [&](const char* name) -> long {
    while (at < b.size()) {  // whitespace and '#' comments up to the end of their line
      if (std::isspace(static_cast<unsigned char>(b[at]))) ++at;
      else if (b[at] == '#') {
        const std::size_t nl = b.find('\n', at);
        if (nl == std::string::npos)
          bad_image(path, fmt::format("header: the comment at byte {} has no line end (LF) before the end of the file", at));
        at = nl;
      } else break;
    }
    if (at >= b.size()) bad_image(path, fmt::format("header cut short: no {} (file of {} bytes)", name, b.size()));
    long v = 0;
    std::size_t digits = 0;
    while (at < b.size() && std::isdigit(static_cast<unsigned char>(b[at]))) {
      if (++digits > 9) bad_image(path, fmt::format("header: {} has too many digits", name));
      v = 10 * v + (b[at++] - '0');
    }
    if (digits == 0) bad_image(path, fmt::format("header: {} expected at byte {}, got '{}'", name, at, b[at]));
    return v;
  };
  const long w = field("width"), h = field("height"), maxval = field("maxval");
  if (w <= 0 || h <= 0) bad_image(path, fmt::format("header: width {} and height {} must be > 0", w, h));
  if (maxval < 1 || maxval > 255)
    bad_image(path, fmt::format("header: maxval {} must be in 1..255 (16-bit images are not read)", maxval));
  if (at >= b.size() || !std::isspace(static_cast<unsigned char>(b[at])))
    bad_image(path, "header: no whitespace after maxval before the pixels");
  at += b.compare(at, 2, "\r\n") == 0 ? 2 : 1;
  check_pixel_count(path, w, h);
  const double need = static_cast<double>(w) * h * (b[1] == '6' ? 3 : 1);
  if (static_cast<double>(b.size() - at) < need)
    bad_image(path, fmt::format("truncated: {} x {} pixels need {} bytes of data, the file has {}", w, h, need,
                                b.size() - at));
}

// The tokens of an ASCII PGM, each with its line: whitespace separates them, '#' starts
// a comment to the end of its line. A CR alone ends a line too: the file is read here,
// not by VTK, whose reader ended comments at LF only.
class PgmTokens {
 public:
  PgmTokens(const std::string& path, const std::string& bytes) : path_(path), b_(bytes) {}

  // The next token, or "" at the end of the file; line() is its line.
  std::string next() {
    skip();
    const std::size_t start = at_;
    while (at_ < b_.size() && !std::isspace(static_cast<unsigned char>(b_[at_])) && b_[at_] != '#') ++at_;
    return b_.substr(start, std::min<std::size_t>(at_ - start, 40));
  }
  std::size_t line() const { return line_; }
  std::size_t bytes_left() const { return b_.size() - at_; }

  // A whole number of at most 9 digits and at most `max` (named `max_name` if not empty);
  // `what()` names it in errors (called only then: it is asked for every pixel).
  template <class What>
  long number(const What& what, long max, const char* max_name = "") {
    const std::string t = next();
    if (t.empty()) fail(fmt::format("the file ends where {} should be", what()));
    if (t.size() > 9 || t.find_first_not_of("0123456789") != std::string::npos)
      fail(fmt::format("{} must be a whole number 0..{}, got '{}'", what(), max, t));
    const long v = std::stol(t);
    if (v > max) fail(fmt::format("{} = {} exceeds {}{}{}", what(), v, max_name, *max_name ? " " : "", max));
    return v;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("{}:{}: {}", path_, line_, what));
  }

 private:
  void skip() {
    while (at_ < b_.size()) {
      const char c = b_[at_];
      if (c == '\n' || (c == '\r' && (at_ + 1 == b_.size() || b_[at_ + 1] != '\n'))) ++line_, ++at_;
      else if (std::isspace(static_cast<unsigned char>(c))) ++at_;
      else if (c == '#') {
        while (at_ < b_.size() && b_[at_] != '\n' && b_[at_] != '\r') ++at_;
      } else break;
    }
  }

  const std::string& path_;
  const std::string& b_;
  std::size_t at_ = 0, line_ = 1;
};

std::uint32_t be32(const std::string& b, std::size_t at) {
  return (std::uint32_t(static_cast<unsigned char>(b[at])) << 24) | (std::uint32_t(static_cast<unsigned char>(b[at + 1])) << 16) |
         (std::uint32_t(static_cast<unsigned char>(b[at + 2])) << 8) | std::uint32_t(static_cast<unsigned char>(b[at + 3]));
}

std::uint32_t crc32(const std::string& b, std::size_t at, std::size_t n) {
  std::uint32_t c = 0xffffffffu;
  for (std::size_t i = at; i < at + n; ++i) {
    c ^= static_cast<unsigned char>(b[i]);
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

// Everything libpng's callbacks and the decode change lives on the heap: after the
// longjmp of an error only objects not modified since setjmp may be read.
struct PngDecode {
  const std::string* bytes = nullptr;
  std::size_t at = 8;
  std::string message;
  std::vector<unsigned char> pixels;
  std::vector<png_bytep> rows;
};

void png_read_from_memory(png_structp png, png_bytep out, png_size_t n) {
  auto* d = static_cast<PngDecode*>(png_get_io_ptr(png));
  if (n > d->bytes->size() - d->at) png_error(png, "file cut short");
  std::memcpy(out, d->bytes->data() + d->at, n);
  d->at += n;
}

[[noreturn]] void png_error_to_message(png_structp png, png_const_charp what) {
  static_cast<PngDecode*>(png_get_error_ptr(png))->message = what ? what : "error";
  png_longjmp(png, 1);
}

void png_quiet_warning(png_structp, png_const_charp) {}

// vtkPNGReader's sequence (VTK 9.1, ExecuteInformation and vtkPNGReaderUpdate2): read the
// info, palette to RGB, grey below 8 bits to 8, tRNS to alpha, byte swap above 8 bits,
// update the info, read the image, read the end. Returns libpng's error, "" if none.
std::string png_decode_as_vtk_does(const std::string& b) {
  const auto d = std::make_unique<PngDecode>();
  d->bytes = &b;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, d.get(), png_error_to_message, png_quiet_warning);
  if (!png) return "out of memory";
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return "out of memory";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return d->message.empty() ? "error" : d->message;
  }
  png_set_read_fn(png, d.get(), png_read_from_memory);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  png_uint_32 width = 0, height = 0;
  int depth = 0, colour = 0, interlace = 0, compression = 0, filter = 0;
  png_get_IHDR(png, info, &width, &height, &depth, &colour, &interlace, &compression, &filter);
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (depth > 8) png_set_swap(png);
  png_read_update_info(png, info);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  d->pixels.resize(row_bytes * height);
  d->rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) d->rows[y] = d->pixels.data() + row_bytes * y;
  png_read_image(png, d->rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return "";
}

// PNG: signature, IHDR (13 bytes, width and height > 0, valid depth/colour type), then
// every chunk whole, with a correct CRC, up to IEND, with image data in between. libpng
// errors inside VTK's reader crash the process (a truncated file: SIGSEGV).
void check_png(const std::string& path, const std::string& b) {
  static const char sig[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
  if (b.size() < 8 || b.compare(0, 8, std::string(sig, 8)) != 0) bad_image(path, "not a PNG file (no PNG signature)");
  if (b.size() < 8 + 12 + 13) bad_image(path, fmt::format("truncated PNG: {} bytes, no complete IHDR chunk", b.size()));
  if (be32(b, 8) != 13 || b.compare(12, 4, "IHDR") != 0)
    bad_image(path, "PNG: the first chunk is not a 13-byte IHDR");
  const std::uint32_t w = be32(b, 16), h = be32(b, 20);
  const int depth = static_cast<unsigned char>(b[24]), colour = static_cast<unsigned char>(b[25]);
  if (w == 0 || h == 0 || w > 0x7fffffffu || h > 0x7fffffffu)
    bad_image(path, fmt::format("PNG: width {} and height {} must be in 1..2^31-1", w, h));
  const bool depth_ok = (colour == 0 && (depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16)) ||
                        (colour == 3 && (depth == 1 || depth == 2 || depth == 4 || depth == 8)) ||
                        ((colour == 2 || colour == 4 || colour == 6) && (depth == 8 || depth == 16));
  if (!depth_ok) bad_image(path, fmt::format("PNG: bit depth {} with colour type {} is not valid", depth, colour));
  check_pixel_count(path, w, h);
  bool idat = false;
  for (std::size_t at = 8;;) {
    if (b.size() - at < 12) bad_image(path, fmt::format("truncated PNG: chunk at byte {} cut short (no IEND)", at));
    const std::uint32_t len = be32(b, at);
    const std::string type = b.substr(at + 4, 4);
    if (len > 0x7fffffffu || b.size() - at - 12 < len)
      bad_image(path, fmt::format("truncated PNG: chunk '{}' at byte {} needs {} bytes, {} left", type, at, len,
                                  b.size() - at - 12));
    if (crc32(b, at + 4, len + 4) != be32(b, at + 8 + len))
      bad_image(path, fmt::format("corrupt PNG: CRC of chunk '{}' at byte {} does not match", type, at));
    idat = idat || type == "IDAT";
    if (type == "IEND") break;
    at += 12 + len;
  }
  if (!idat) bad_image(path, "PNG: no image data (IDAT chunk)");
  // The compressed data and the chunk order can still be wrong with correct CRCs. Any
  // libpng error inside vtkPNGReader crashes the process (its setjmp is in a function
  // that has returned), so the file is decoded here first with exactly the calls the
  // reader makes (libpng's simplified API let through an IHDR after the image data,
  // which png_read_end refuses: a crash found by tests/fuzz).
  const std::string error = png_decode_as_vtk_does(b);
  if (!error.empty()) bad_image(path, fmt::format("corrupt PNG: {}", error));  // warnings (e.g. iCCP) pass
}

// A P2 file as the image VTK's readers would give: one component per pixel, y up.
vtkSmartPointer<vtkImageData> ascii_pgm_image(const std::string& path) {
  const GreyImage g = read_ascii_pgm(path);
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(g.width, g.height, 1);
  img->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
  std::copy(g.value.begin(), g.value.end(), static_cast<std::uint16_t*>(img->GetScalarPointer()));
  return img;
}

// The file name's extension, lower case.
std::string extension(const std::string& path) {
  std::string ext = path.substr(path.find_last_of('.') + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// The shoelace sum, zero for a degenerate polygon (polygon_properties refuses one: an
// open iso-line along a straight stretch of the border encloses nothing).
double signed_area(const Polygon& p) {
  double a2 = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) a2 += (p[k] - p[0]).x() * (p[(k + 1) % p.size()] - p[0]).y() -
                                                  (p[k] - p[0]).y() * (p[(k + 1) % p.size()] - p[0]).x();
  return 0.5 * a2;
}

bool pnm_extension(const std::string& ext) { return ext == "pgm" || ext == "pnm" || ext == "ppm"; }

vtkSmartPointer<vtkImageReader2> reader_for(const std::string& path) {
  const std::string ext = extension(path);
  vtkSmartPointer<vtkImageReader2> r;
  if (ext == "png") {
    check_png(path, file_bytes(path));
    r = vtkSmartPointer<vtkPNGReader>::New();
  } else if (pnm_extension(ext)) {
    check_pnm(path, file_bytes(path));
    r = vtkSmartPointer<vtkPNMReader>::New();
  } else {
    throw std::runtime_error(fmt::format("{}: unknown image type '.{}' (use .png or .pgm)", path, ext));
  }
  if (!r->CanReadFile(path.c_str())) throw std::runtime_error(fmt::format("{}: not a readable {} image", path, ext));
  r->SetFileName(path.c_str());
  return r;
}

}  // namespace

GreyImage read_ascii_pgm(const std::string& path) {
  const std::string b = file_bytes(path);
  PgmTokens t(path, b);
  const std::string magic = t.next();
  if (magic != "P2") t.fail(fmt::format("not an ASCII PGM: magic number '{}' (need P2)", magic));
  GreyImage g;
  const auto named = [](const char* name) { return [name] { return std::string(name); }; };
  g.width = static_cast<int>(t.number(named("width"), 999999999));
  g.height = static_cast<int>(t.number(named("height"), 999999999));
  if (g.width == 0 || g.height == 0) t.fail(fmt::format("width {} and height {} must be > 0", g.width, g.height));
  check_pixel_count(path, g.width, g.height);
  g.maxval = static_cast<int>(t.number(named("maxval"), 65535));
  if (g.maxval == 0) t.fail("maxval = 0 must be in 1..65535");
  // Each value takes a digit and a separator but the last: fewer bytes cannot hold them,
  // and nothing is allocated for a size the file does not have.
  const double n = static_cast<double>(g.width) * g.height;
  if (static_cast<double>(t.bytes_left()) < 2.0 * n)
    t.fail(fmt::format("truncated: {} x {} pixels need at least {} bytes of values, {} are left", g.width, g.height,
                       2.0 * n, t.bytes_left()));
  g.value.resize(static_cast<std::size_t>(n));
  for (int row = 0; row < g.height; ++row)
    for (int col = 0; col < g.width; ++col) {
      const auto what = [&] { return fmt::format("the pixel value of row {}, column {} (from 1, top left)", row + 1, col + 1); };
      g.value[static_cast<std::size_t>(g.height - 1 - row) * g.width + col] =
          static_cast<std::uint16_t>(t.number(what, g.maxval, "maxval"));
    }
  const std::string extra = t.next();
  if (!extra.empty())
    t.fail(fmt::format("'{}' after the last of the {} x {} pixel values", extra, g.width, g.height));
  return g;
}

TracedGrains image_grain_contours(const std::string& path, const ImageContourOptions& opt) {
  // P2 is decoded here; every other format by its VTK reader, after its checks.
  vtkSmartPointer<vtkImageData> img;
  if (pnm_extension(extension(path)) && file_bytes_head(path, 2) == "P2") {
    img = ascii_pgm_image(path);
  } else {
    auto reader = reader_for(path);
    reader->Update();
    img = reader->GetOutput();
  }
  vtkDataArray* px = img->GetPointData()->GetScalars();
  if (!px || px->GetNumberOfTuples() == 0) throw std::runtime_error(fmt::format("{}: image has no pixels", path));
  // Grey level = mean of the colour components (alpha excluded), so RGB(A) works too.
  const int nc = px->GetNumberOfComponents(), ncol = nc == 2 || nc == 4 ? nc - 1 : nc;
  vtkNew<vtkImageData> grey;
  grey->SetDimensions(img->GetDimensions());
  grey->AllocateScalars(VTK_DOUBLE, 1);
  double lo = INFINITY, hi = -INFINITY;
  for (vtkIdType i = 0; i < px->GetNumberOfTuples(); ++i) {
    double g = 0.0;
    for (int c = 0; c < ncol; ++c) g += px->GetComponent(i, c);
    g /= ncol;
    grey->GetPointData()->GetScalars()->SetComponent(i, 0, g);
    lo = std::min(lo, g), hi = std::max(hi, g);
  }
  if (!(hi > lo)) throw std::runtime_error(fmt::format("{}: image is uniform (grey level {}), no grains", path, lo));

  vtkNew<vtkContourFilter> contour;
  contour->SetInputData(grey);
  contour->SetValue(0, lo + opt.threshold * (hi - lo));
  vtkNew<vtkStripper> stripper;  // joins the marching-squares segments into polylines
  stripper->SetInputConnection(contour->GetOutputPort());
  stripper->JoinContiguousSegmentsOn();
  stripper->Update();
  vtkPolyData* lines = stripper->GetOutput();

  std::vector<Polygon> loops;
  TracedGrains traced;
  vtkCellArray* cells = lines->GetLines();
  vtkNew<vtkIdList> ids;
  for (cells->InitTraversal(); cells->GetNextCell(ids);) {
    const vtkIdType n = ids->GetNumberOfIds();
    const bool open = ids->GetId(0) != ids->GetId(n - 1);
    Polygon p;
    for (vtkIdType k = 0; k + (open ? 0 : 1) < n; ++k) {
      double x[3];
      lines->GetPoint(ids->GetId(k), x);
      p.emplace_back(x[0] * opt.pixel_size, x[1] * opt.pixel_size);
    }
    if (p.size() < 3) continue;
    const double a = signed_area(p);  // for an open line, closed by its chord
    if (std::abs(a) < opt.min_pixels * opt.pixel_size * opt.pixel_size) continue;
    if (open) {
      ++traced.cut_by_border;
      continue;
    }
    if (a < 0.0) std::reverse(p.begin(), p.end());
    loops.push_back(std::move(p));
  }
  // The iso-lines are the same whichever side is the grain, so bright and dark grains
  // need no option; a loop inside another loop is a hole of that grain and is skipped.
  for (std::size_t i = 0; i < loops.size(); ++i) {
    bool nested = false;
    for (std::size_t j = 0; j < loops.size() && !nested; ++j)
      nested = j != i && polygon_contains(loops[j], loops[i].front());
    if (!nested) traced.grains.push_back(loops[i]);
  }
  return traced;
}

}  // namespace fdem
