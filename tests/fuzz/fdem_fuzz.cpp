// fdem_fuzz: the input side of tests/fuzz/run.sh (docs/reliability.md, "Fuzz harness").
//
//   fdem_fuzz seeds DIR
//       writes the seed inputs that no fourier_gen subcommand makes: DIR/grains.pgm and
//       DIR/grains.png (binary images of three D3 = 0.12 grains), DIR/grains_ascii.pgm
//       (the same as ASCII PGM, P2, of 16 bits) and DIR/dumps/ (a pair of
//       micromechanics dumps, contacts.100.csv / grains.100.csv, of a ring of bodies).
//       Also DIR/shear.csv, a shear curve of fix fdem/csv's columns (fdem_metrics), and
//       DIR/restart/shear.1000.restart (4 kB of bytes standing for a restart file) with
//       its seal shear.1000.restart.sum (liggghts_plugin/restart_seal.h).
//   fdem_fuzz grain-dump PACKING_DIR OUT
//       writes OUT, a grain dump of fix fdem/dump with the packing's grains at their own
//       poses (fourier_gen restate's seed).
//   fdem_fuzz restart-seal RESTART
//       the check fdem/check_restart and the runner make before a restart file is read:
//       prints what is wrong with RESTART against RESTART.sum, exit 1; exit 0 if nothing.
//   fdem_fuzz settings FILE DEFAULTS
//       the solver's -var options: FILE holds one "NAME VALUE..." per line, DEFAULTS is
//       input_scripts/in.fdem_defaults (the index variables the script defines, and their
//       defaults); checks them as fdem/check_settings does (liggghts_plugin/
//       run_settings.h). Exit 1 with one line per problem, 0 if none.
//   fdem_fuzz mutate IN OUT SEED [--mode text|pgm|png] [--oracle]
//       writes a mutation of IN to OUT, chosen by SEED (any string) alone: the same SEED
//       gives the same bytes on every machine (SplitMix64, no std:: distributions).
//       Prints one line: the operations applied, then "expect=refuse" when the last one
//       makes the file one that its reader must refuse (empty; with --oracle, a value on
//       a data line replaced by nan/inf), else "expect=any".
//
// Mutations: bit flips, byte overwrites, truncation, duplicated / removed / swapped /
// repeated lines, numbers replaced by huge, tiny, negative or integer-overflowing values,
// nan / inf, an empty file, binary junk, a very long line, separators added or removed,
// CRLF / CR line ends; PGM header fields; PNG chunks mutated with their CRC recomputed
// (so that the data reaches the decoder), IHDR fields, chunks duplicated / dropped /
// inserted.
#include "core/fourier_contour.h"
#include "core/micro_dump.h"
#include "core/packing_reader.h"
#include "liggghts_plugin/restart_seal.h"
#include "liggghts_plugin/run_settings.h"

#include <png.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Rng {  // SplitMix64: fixed output for a given state on every platform
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
  bool chance(int percent) { return below(100) < static_cast<std::size_t>(percent); }
};

std::uint64_t hash_seed(const std::string& s) {  // FNV-1a
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  if (!out) throw std::runtime_error(path + ": cannot write");
}

// ---------------------------------------------------------------- text helpers

struct Line {
  std::size_t begin, end;  // [begin, end) without the '\n'
};

std::vector<Line> lines_of(const std::string& t) {
  std::vector<Line> v;
  std::size_t at = 0;
  while (at < t.size()) {
    const std::size_t nl = t.find('\n', at);
    const std::size_t e = nl == std::string::npos ? t.size() : nl;
    v.push_back({at, e});
    at = nl == std::string::npos ? t.size() : nl + 1;
  }
  return v;
}

bool separator(char c) { return c == ',' || c == ' ' || c == '\t' || c == '=' || c == '\r' || c == '\n'; }
bool number_char(char c) { return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-'; }

struct Token {
  std::size_t begin, end;
  bool data;  // on a line that has no '#' before it: a value its reader must take
};

// Whole fields that look like numbers: a run of number characters with a digit, between
// separators (or the ends of the file). "r0" in a header is not one, nor "0.1.0" in "v0.1.0".
std::vector<Token> numeric_tokens(const std::string& t) {
  std::vector<Token> v;
  bool hash_on_line = false;
  for (std::size_t i = 0; i < t.size();) {
    if (t[i] == '\n') hash_on_line = false;
    if (t[i] == '#') hash_on_line = true;
    if (!number_char(t[i]) || (i > 0 && !separator(t[i - 1]))) {
      ++i;
      continue;
    }
    std::size_t j = i;
    bool digit = false;
    while (j < t.size() && number_char(t[j])) digit = digit || (t[j] >= '0' && t[j] <= '9'), ++j;
    if (digit && (j == t.size() || separator(t[j]))) v.push_back({i, j, !hash_on_line});
    i = j;
  }
  return v;
}

const char* const kSpecial[] = {"1e308",  "-1e308", "1e309", "-1e309", "1e-320", "4.9e-324", "0",   "-0",
                                "1e6",    "1e7",    "-1",    "2147483647", "2147483648", "-2147483649",
                                "4294967296", "9223372036854775807", "9223372036854775808",
                                "-9223372036854775809", "18446744073709551616", "123456789012345678901234567890",
                                "0x10",   "+5",     "1.",    ".5",    "5e",    "--1",   "1e+",  "00000000000000000001",
                                "3.5",    "1e-9",   "1e-12", "1e100", "100000000", "1000000000", "1e8"};
const char* const kNonFinite[] = {"nan", "NaN", "-nan", "inf", "-inf", "Infinity", "1e999", "-1e999"};

// ---------------------------------------------------------------- mutations

struct Mutator {
  Rng rng;
  std::string bytes;
  std::string ops;
  bool expect_refuse = false;

  void note(const std::string& op) { ops += (ops.empty() ? "" : ",") + op; }

  void bit_flips() {
    if (bytes.empty()) return note("flip(empty)");
    const std::size_t n = 1 + rng.below(8);
    for (std::size_t k = 0; k < n; ++k) bytes[rng.below(bytes.size())] ^= static_cast<char>(1u << rng.below(8));
    note("flip" + std::to_string(n));
  }
  void byte_set() {
    if (bytes.empty()) return note("set(empty)");
    static const char interesting[] = {'\0', '\xff', '\n', '\r', ',', '-', '.', 'e', '#', ' ', '9', '\x7f', '"'};
    const std::size_t n = 1 + rng.below(4);
    for (std::size_t k = 0; k < n; ++k)
      bytes[rng.below(bytes.size())] =
          rng.chance(50) ? interesting[rng.below(sizeof interesting)] : static_cast<char>(rng.below(256));
    note("set" + std::to_string(n));
  }
  void truncate() {
    const std::size_t at = rng.below(bytes.size() + 1);
    bytes.resize(at);
    note("truncate@" + std::to_string(at));
  }
  void line_op() {
    std::vector<Line> ls = lines_of(bytes);
    if (ls.empty()) return note("line(empty)");
    const Line a = ls[rng.below(ls.size())], b = ls[rng.below(ls.size())];
    const std::string la = bytes.substr(a.begin, a.end - a.begin), lb = bytes.substr(b.begin, b.end - b.begin);
    switch (rng.below(5)) {
      case 0:  // duplicate a line in place
        bytes.insert(a.begin, la + "\n");
        return note("dupline");
      case 1:  // remove a line
        bytes.erase(a.begin, std::min(bytes.size(), a.end + 1) - a.begin);
        return note("rmline");
      case 2:  // copy a line to another place
        bytes.insert(b.begin, la + "\n");
        return note("copyline");
      case 3: {  // swap two lines
        if (a.begin == b.begin) return note("swap(same)");
        const Line first = a.begin < b.begin ? a : b, second = a.begin < b.begin ? b : a;
        const std::string l1 = bytes.substr(first.begin, first.end - first.begin);
        const std::string l2 = bytes.substr(second.begin, second.end - second.begin);
        bytes.replace(second.begin, second.end - second.begin, l1);
        bytes.replace(first.begin, first.end - first.begin, l2);
        return note("swap");
      }
      default: {  // repeat a block of lines 2..8 times
        const std::size_t lo = std::min(a.begin, b.begin), hi = std::min(bytes.size(), std::max(a.end, b.end) + 1);
        const std::string block = bytes.substr(lo, hi - lo);
        const std::size_t times = 2 + rng.below(7);
        std::string rep;
        for (std::size_t k = 0; k < times; ++k) rep += block;
        bytes.replace(lo, hi - lo, rep);
        return note("repeat" + std::to_string(times));
      }
    }
  }
  // head: one of the first 8 numbers (versions, counts, sizes in headers).
  void number_special(bool head = false) {
    const std::vector<Token> ts = numeric_tokens(bytes);
    if (ts.empty()) return note("num(none)");
    const Token t = ts[rng.below(head ? std::min<std::size_t>(ts.size(), 8) : ts.size())];
    std::string with;
    switch (rng.below(4)) {
      case 0: with = "-" + bytes.substr(t.begin, t.end - t.begin); break;  // negated (or "--x")
      case 1: with = bytes.substr(ts[rng.below(ts.size())].begin, 40); with = with.substr(0, with.find_first_of(",\n \t\r=")); break;  // another token
      default: with = kSpecial[rng.below(std::size(kSpecial))];
    }
    bytes.replace(t.begin, t.end - t.begin, with);
    note("num=" + with);
  }
  void number_nonfinite(bool oracle) {
    std::vector<Token> ts = numeric_tokens(bytes);
    if (oracle) {
      std::vector<Token> data;
      for (const Token& t : ts)
        if (t.data) data.push_back(t);
      ts = data;
    }
    if (ts.empty()) return note("nonfinite(none)");
    const Token t = ts[rng.below(ts.size())];
    const std::string with = kNonFinite[rng.below(std::size(kNonFinite))];
    bytes.replace(t.begin, t.end - t.begin, with);
    note("nonfinite=" + with);
    if (oracle) expect_refuse = true;
  }
  void empty() {
    bytes.clear();
    note("empty");
    expect_refuse = true;
  }
  void junk() {
    std::string j(1 + rng.below(4096), '\0');
    for (char& c : j) c = static_cast<char>(rng.below(256));
    if (rng.chance(50)) {
      bytes = j;
      note("junk" + std::to_string(j.size()));
    } else {
      bytes.insert(rng.below(bytes.size() + 1), j.substr(0, 1 + rng.below(64)));
      note("insertjunk");
    }
  }
  void long_line() {
    static const char* fills[] = {"1", ",", "9", " ", "0.5,"};
    const char* f = fills[rng.below(std::size(fills))];
    std::string l;
    const std::size_t n = 1000 + rng.below(60000);
    while (l.size() < n) l += f;
    const std::vector<Line> ls = lines_of(bytes);
    const std::size_t at = ls.empty() ? 0 : ls[rng.below(ls.size())].begin;
    bytes.insert(at, l + "\n");
    note("longline" + std::to_string(l.size()));
  }
  void separators() {
    std::vector<std::size_t> seps;
    for (std::size_t i = 0; i < bytes.size(); ++i)
      if (bytes[i] == ',' || bytes[i] == ' ') seps.push_back(i);
    if (rng.chance(50) && !seps.empty()) {
      bytes.erase(seps[rng.below(seps.size())], 1);
      note("rmsep");
    } else {
      bytes.insert(rng.below(bytes.size() + 1), rng.chance(50) ? "," : " ");
      note("addsep");
    }
  }
  void line_ends() {
    std::string out;
    switch (rng.below(3)) {
      case 0:
        for (char c : bytes) out += c == '\n' ? std::string("\r\n") : std::string(1, c);
        note("crlf");
        break;
      case 1:
        for (char c : bytes) out += c == '\n' ? '\r' : c;
        note("cr");
        break;
      default:
        out = bytes;
        while (!out.empty() && out.back() == '\n') out.pop_back();
        note("nofinalnewline");
    }
    bytes = out;
  }

  void generic() {
    switch (rng.below(12)) {
      case 0: return bit_flips();
      case 1: return byte_set();
      case 2: return truncate();
      case 3: case 4: return line_op();
      case 5: return number_special();
      case 6: return number_special(rng.chance(50));
      case 7: return number_nonfinite(false);
      case 8: return junk();
      case 9: return long_line();
      case 10: return separators();
      default: return line_ends();
    }
  }

  // PGM: the header's width, height or maxval replaced by an edge value, or pixel rows cut.
  void pgm_header() {
    const std::vector<Token> ts = numeric_tokens(bytes.substr(0, std::min<std::size_t>(bytes.size(), 64)));
    if (ts.empty()) return note("pgm(no header)");
    static const char* values[] = {"0", "1", "-1", "2", "65535", "65536", "256", "99999999", "999999999",
                                   "9999999999", "46341", "100000000", "1e3", ""};
    const Token t = ts[rng.below(std::min<std::size_t>(ts.size(), 3))];
    const std::string with = values[rng.below(std::size(values))];
    bytes.replace(t.begin, t.end - t.begin, with);
    note("pgmfield=" + with);
  }

  // PNG chunks: (offset, length) of each whole chunk.
  struct Chunk {
    std::size_t at;
    std::uint32_t len;
  };
  static std::uint32_t be32(const std::string& b, std::size_t at) {
    return (std::uint32_t(static_cast<unsigned char>(b[at])) << 24) | (std::uint32_t(static_cast<unsigned char>(b[at + 1])) << 16) |
           (std::uint32_t(static_cast<unsigned char>(b[at + 2])) << 8) | std::uint32_t(static_cast<unsigned char>(b[at + 3]));
  }
  static void put32(std::string& b, std::size_t at, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) b[at + k] = static_cast<char>((v >> (24 - 8 * k)) & 0xff);
  }
  static std::uint32_t crc32(const std::string& b, std::size_t at, std::size_t n) {
    std::uint32_t c = 0xffffffffu;
    for (std::size_t i = at; i < at + n; ++i) {
      c ^= static_cast<unsigned char>(b[i]);
      for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
  }
  std::vector<Chunk> chunks() const {
    std::vector<Chunk> v;
    for (std::size_t at = 8; at + 12 <= bytes.size();) {
      const std::uint32_t len = be32(bytes, at);
      if (len > bytes.size() - at - 12) break;
      v.push_back({at, len});
      at += 12 + len;
    }
    return v;
  }
  static std::string chunk(const std::string& type, const std::string& data) {
    std::string c(4, '\0');
    put32(c, 0, static_cast<std::uint32_t>(data.size()));
    c += type + data + std::string(4, '\0');
    put32(c, c.size() - 4, crc32(c, 4, data.size() + 4));
    return c;
  }
  void fix_crc(const Chunk& c) { put32(bytes, c.at + 8 + c.len, crc32(bytes, c.at + 4, c.len + 4)); }

  void png_op() {
    std::vector<Chunk> cs = chunks();
    if (bytes.size() < 8 || cs.empty()) return bit_flips();
    const Chunk c = cs[rng.below(cs.size())];
    switch (rng.below(6)) {
      case 0: {  // IHDR fields with a correct CRC: sizes, depth, colour type, methods
        const Chunk h = cs[0];
        if (h.len != 13) return note("ihdr(not 13)");
        static const std::uint32_t sizes[] = {0, 1, 2, 3, 7, 255, 10000, 65535, 100000, 1u << 20, 0x7fffffffu, 0x80000000u,
                                              0xffffffffu};
        const std::size_t field = rng.below(7);
        if (field < 2) {
          const std::uint32_t v = sizes[rng.below(std::size(sizes))];
          put32(bytes, h.at + 8 + 4 * field, v);
          note(std::string(field == 0 ? "width=" : "height=") + std::to_string(v));
        } else {  // depth, colour, compression, filter, interlace
          const unsigned v = rng.chance(50) ? static_cast<unsigned>(rng.below(256)) : static_cast<unsigned>(rng.below(17));
          bytes[h.at + 8 + 8 + (field - 2)] = static_cast<char>(v);
          note("ihdr[" + std::to_string(8 + field - 2) + "]=" + std::to_string(v));
        }
        return fix_crc(h);
      }
      case 1: {  // chunk data bytes changed, CRC recomputed: the decoder sees them
        if (c.len == 0) return note("chunkdata(empty)");
        const std::size_t n = 1 + rng.below(8);
        for (std::size_t k = 0; k < n; ++k)
          bytes[c.at + 8 + rng.below(c.len)] = static_cast<char>(rng.below(256));
        note("chunkdata" + std::to_string(n) + "+crc");
        return fix_crc(c);
      }
      case 2: {  // chunk data cut short, length and CRC made consistent
        if (c.len == 0) return note("chunkcut(empty)");
        const std::uint32_t keep = static_cast<std::uint32_t>(rng.below(c.len));
        const std::string type = bytes.substr(c.at + 4, 4), data = bytes.substr(c.at + 8, keep);
        bytes.replace(c.at, 12 + c.len, chunk(type, data));
        return note("chunkcut" + std::to_string(keep) + "+crc");
      }
      case 3:  // chunk dropped
        bytes.erase(c.at, 12 + c.len);
        return note("dropchunk");
      case 4:  // chunk duplicated
        bytes.insert(c.at, bytes.substr(c.at, 12 + c.len));
        return note("dupchunk");
      default: {  // a chunk inserted: ancillary text, a palette, a junk ICC profile, another IHDR
        static const char* types[] = {"tEXt", "PLTE", "iCCP", "IHDR", "IDAT", "tRNS", "gAMA", "zTXt", "sBIT"};
        const std::string type = types[rng.below(std::size(types))];
        std::string data(rng.below(64), '\0');
        for (char& b : data) b = static_cast<char>(rng.below(256));
        bytes.insert(cs[rng.below(cs.size())].at, chunk(type, data));
        return note("insert" + type);
      }
    }
  }
};

// ---------------------------------------------------------------- seeds

std::vector<unsigned char> grain_image(int W, int H) {
  fdem::SpectrumLaw law;
  law.d3 = 0.12;
  std::mt19937_64 rng(11);
  std::vector<fdem::Polygon> grains;
  for (int k = 0; k < 3; ++k) {
    fdem::Polygon p = fdem::grain_contour(fdem::random_grain_shape(fdem::spectrum_from_law(law), rng), 20.0);
    for (fdem::Vec2& v : p) v += fdem::Vec2(30.0 + 55.0 * k, 32.0);
    grains.push_back(p);
  }
  std::vector<unsigned char> px(static_cast<std::size_t>(W) * H, 0);
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      bool in = false;
      for (const fdem::Polygon& p : grains)
        for (std::size_t a = 0, b = p.size() - 1; a < p.size(); b = a++)
          if ((p[a].y() > j) != (p[b].y() > j) &&
              i < p[b].x() + (j - p[b].y()) * (p[a].x() - p[b].x()) / (p[a].y() - p[b].y()))
            in = !in;
      px[static_cast<std::size_t>(j) * W + i] = in ? 255 : 0;
    }
  return px;
}

void write_seeds(const std::string& dir) {
  fs::create_directories(fs::path(dir) / "dumps");
  const int W = 170, H = 64;
  const std::vector<unsigned char> px = grain_image(W, H);
  spit(dir + "/grains.pgm", "P5\n# fdem_fuzz seed\n" + std::to_string(W) + " " + std::to_string(H) + "\n255\n" +
                                std::string(px.begin(), px.end()));
  // The same picture as ASCII PGM of 16 bits, with comments in the header and the pixels.
  std::string ascii = "P2\n# fdem_fuzz seed: ASCII PGM\n" + std::to_string(W) + " " + std::to_string(H) + "\n65535\n";
  for (int j = 0; j < H; ++j) {
    for (int i = 0; i < W; ++i) ascii += (i == 0 ? "" : " ") + std::to_string(px[static_cast<std::size_t>(j) * W + i] * 257);
    ascii += j % 16 == 15 ? "\n# row " + std::to_string(j + 1) + "\n" : "\n";
  }
  spit(dir + "/grains_ascii.pgm", ascii);
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = W;
  image.height = H;
  image.format = PNG_FORMAT_GRAY;
  if (!png_image_write_to_file(&image, (dir + "/grains.png").c_str(), 0, px.data(), 0, nullptr))
    throw std::runtime_error(std::string("grains.png: ") + image.message);
  png_image_free(&image);

  // Twelve bodies on a ring, each touching the next (as tests/postproc/test_reduce_cli.cpp).
  const std::int64_t step = 100;
  const fdem::CellHeader cell{step, 0.3, 0.3, 1.0};
  fdem::ContactDump contacts{cell, {}};
  fdem::GrainDump grains{cell, {}};
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    grains.grains.push_back({i + 1, 0.15 + 0.05 * std::cos(a), 0.15 + 0.05 * std::sin(a), 0.1 * i - 0.5, 1e-4 * i});
    fdem::Contact c;
    c.body_p = i + 1;
    c.body_q = (i + 1) % n + 1;
    c.sphere_p = 10 * i;
    c.sphere_q = 10 * ((i + 1) % n);
    const double b = a + M_PI / n + M_PI / 2;
    c.normal = {std::cos(b), std::sin(b)};
    c.force = (100.0 + 3 * i) * c.normal + fdem::Vec2(-std::sin(b), std::cos(b)) * (5.0 * i - 20);
    c.branch = 0.026 * c.normal;
    c.contact_point = 0.013 * c.normal;
    // The last closes the ring: 12 -> 1 is written 1 -> 12 (body_p < body_q,
    // docs/formats.md), seen from body 1: normal, force and branch reversed, the contact
    // point (from centroid(p)) becomes cpoint - branch.
    if (c.body_p > c.body_q) {
      std::swap(c.body_p, c.body_q);
      std::swap(c.sphere_p, c.sphere_q);
      c.normal = -c.normal;
      c.force = -c.force;
      c.contact_point -= c.branch;
      c.branch = -c.branch;
    }
    contacts.contacts.push_back(c);
  }
  fdem::write_contact_dump(dir + "/dumps/" + fdem::contact_dump_name(step), contacts);
  fdem::write_grain_dump(dir + "/dumps/" + fdem::grain_dump_name(step), grains);

  // A shear curve with fix fdem/csv's columns: q/p rising to a peak, then softening.
  std::string csv =
      "step,time,eps_a,eps_v,sxx,syy,sxy,p,q,q_over_p,inertial_number,n_contacts,unbalanced_ratio,coordination,"
      "a_c,theta_c,a_n,theta_n,a_t,theta_t,psi6_local,psi6_global\n";
  for (int k = 0; k <= 40; ++k) {
    const double e = 0.0025 * k, qp = 0.5 * e / (0.01 + e) * (1.0 - 2.0 * e), syy = 1e6 * (1 + qp) / (1 - qp);
    csv += std::to_string(52000 + 1000 * k) + "," + std::to_string(0.16 + 0.005 * k) + "," + std::to_string(e) + "," +
           std::to_string(0.002 * std::sin(20 * e)) + ",1e6," + std::to_string(syy) + ",1500," +
           std::to_string(0.5 * (1e6 + syy)) + "," + std::to_string(0.5 * (syy - 1e6)) + "," + std::to_string(qp) +
           ",6e-4," + std::to_string(4100 - 3 * k) + ",0.004,4.1,0.05,1.5,0.3,1.5,0.1,1.5,0.86,0.32\n";
  }
  spit(dir + "/shear.csv", csv);

  fs::create_directories(fs::path(dir) / "restart");
  Rng rng{hash_seed("restart")};
  std::string restart(4096, '\0');
  for (char& b : restart) b = static_cast<char>(rng.below(256));
  spit(dir + "/restart/shear.1000.restart", restart);
  fdem::write_restart_seal(dir + "/restart/shear.1000.restart", 2, {2, 1, 1});
}

// The packing's grains at their own poses, as fix fdem/dump writes them (body = id + 1).
void write_grain_dump_of(const std::string& packing_dir, const std::string& out) {
  const fdem::Packing p = fdem::read_packing(packing_dir, {/*contours=*/false});
  fdem::GrainDump d{fdem::CellHeader{0, p.Lx, p.Ly, p.thickness}, {}};
  for (const fdem::PackingGrain& g : p.grains) d.grains.push_back({g.id + 1, g.x, g.y, g.theta, 0.0});
  fdem::write_grain_dump(out, d);
}

// Whitespace-separated words of each line of `text`.
std::vector<std::vector<std::string>> words_of_lines(const std::string& text) {
  std::vector<std::vector<std::string>> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ws(line);
    std::vector<std::string> w;
    for (std::string x; ws >> x;) w.push_back(x);
    if (!w.empty()) lines.push_back(w);
  }
  return lines;
}

// fdem/check_settings on the -var options of `file` (fdem_fuzz settings).
int check_settings(const std::string& file, const std::string& defaults) {
  std::vector<fdem::VariableGiven> given, defined;
  for (auto& w : words_of_lines(slurp(file))) given.push_back({w[0], {w.begin() + 1, w.end()}});
  for (auto& w : words_of_lines(slurp(defaults)))
    if (w.size() >= 4 && w[0] == "variable" && w[2] == "index") defined.push_back({w[1], {w[3]}});
  std::vector<std::string> errors = fdem::check_command_line_variables(given, defined);
  // What LIGGGHTS's variable->retrieve gives: the first -var of a name, else the default.
  const auto lookup = [&](const std::string& name) -> std::optional<std::string> {
    for (const auto* list : {&given, &defined})
      for (const fdem::VariableGiven& v : *list)
        if (v.name == name) return v.values.empty() ? std::string() : v.values[0];
    return std::nullopt;
  };
  for (std::string& e : fdem::check_biaxial_settings(lookup)) errors.push_back(std::move(e));
  for (const std::string& e : errors) std::cerr << file << ": " << e << "\n";
  return errors.empty() ? 0 : 1;
}

int usage() {
  std::cerr << "usage: fdem_fuzz seeds DIR\n"
               "       fdem_fuzz grain-dump PACKING_DIR OUT\n"
               "       fdem_fuzz restart-seal RESTART\n"
               "       fdem_fuzz settings FILE DEFAULTS\n"
               "       fdem_fuzz mutate IN OUT SEED [--mode text|pgm|png] [--oracle]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc == 3 && std::string(argv[1]) == "seeds") {
      write_seeds(argv[2]);
      return 0;
    }
    if (argc == 4 && std::string(argv[1]) == "grain-dump") {
      write_grain_dump_of(argv[2], argv[3]);
      return 0;
    }
    if (argc == 4 && std::string(argv[1]) == "settings") return check_settings(argv[2], argv[3]);
    if (argc == 3 && std::string(argv[1]) == "restart-seal") {
      const std::string problem = fdem::restart_seal_problem(argv[2]);
      if (problem.empty()) return 0;
      std::cerr << problem << "\n";
      return 1;
    }
    if (argc < 5 || std::string(argv[1]) != "mutate") return usage();
    std::string mode = "text";
    bool oracle = false;
    for (int k = 5; k < argc; ++k) {
      const std::string a = argv[k];
      if (a == "--oracle") oracle = true;
      else if (a == "--mode" && k + 1 < argc) mode = argv[++k];
      else return usage();
    }
    if (mode != "text" && mode != "pgm" && mode != "png") return usage();
    Mutator m{Rng{hash_seed(argv[4])}, slurp(argv[2]), "", false};
    const std::size_t n_ops = 1 + m.rng.below(3);
    for (std::size_t k = 0; k < n_ops; ++k) {
      if (mode == "png" && m.rng.chance(70)) m.png_op();
      else if (mode == "pgm" && m.rng.chance(40)) m.pgm_header();
      else m.generic();
    }
    // Last, so that nothing after it can undo it: a mutation the reader must refuse.
    const std::size_t last = m.rng.below(100);
    if (last < 3) m.empty();
    else if (oracle && mode == "text" && last < 15) m.number_nonfinite(true);
    spit(argv[3], m.bytes);
    std::cout << m.ops << " expect=" << (m.expect_refuse ? "refuse" : "any") << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "fdem_fuzz: " << e.what() << "\n";
    return 1;
  }
}
