#include "liggghts_plugin/restart_seal.h"

#include <fmt/format.h>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fdem {

namespace {

// FIPS 180-4 SHA-256.
class Sha256 {
 public:
  void add(const unsigned char* data, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) {
      block_[fill_++] = data[k];
      if (fill_ == 64) {
        compress();
        fill_ = 0;
      }
    }
    bits_ += 8 * static_cast<std::uint64_t>(n);
  }
  std::string hex() {
    const std::uint64_t bits = bits_;
    const unsigned char one = 0x80, zero = 0;
    add(&one, 1);
    while (fill_ != 56) add(&zero, 1);
    unsigned char len[8];
    for (int k = 0; k < 8; ++k) len[k] = static_cast<unsigned char>(bits >> (56 - 8 * k));
    add(len, 8);
    std::string out;
    for (std::uint32_t w : h_) out += fmt::format("{:08x}", w);
    return out;
  }

 private:
  static std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }
  void compress() {
    static constexpr std::uint32_t k[64] = {
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
        0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
        0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
        0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
        0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
        0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
        0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
        0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
        0xc67178f2};
    std::uint32_t w[64];
    for (int t = 0; t < 16; ++t)
      w[t] = (std::uint32_t{block_[4 * t]} << 24) | (std::uint32_t{block_[4 * t + 1]} << 16) |
             (std::uint32_t{block_[4 * t + 2]} << 8) | std::uint32_t{block_[4 * t + 3]};
    for (int t = 16; t < 64; ++t) {
      const std::uint32_t s0 = rotr(w[t - 15], 7) ^ rotr(w[t - 15], 18) ^ (w[t - 15] >> 3);
      const std::uint32_t s1 = rotr(w[t - 2], 17) ^ rotr(w[t - 2], 19) ^ (w[t - 2] >> 10);
      w[t] = w[t - 16] + s0 + w[t - 7] + s1;
    }
    std::uint32_t a = h_[0], b = h_[1], c = h_[2], d = h_[3], e = h_[4], f = h_[5], g = h_[6],
                  h = h_[7];
    for (int t = 0; t < 64; ++t) {
      const std::uint32_t t1 =
          h + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + k[t] + w[t];
      const std::uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
      h = g;
      g = f;
      f = e;
      e = d + t1;
      d = c;
      c = b;
      b = a;
      a = t1 + t2;
    }
    const std::uint32_t v[8] = {a, b, c, d, e, f, g, h};
    for (int i = 0; i < 8; ++i) h_[i] += v[i];
  }

  std::uint32_t h_[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                         0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  unsigned char block_[64] = {};
  std::size_t fill_ = 0;
  std::uint64_t bits_ = 0;
};

}  // namespace

std::string sha256_hex(const std::string& bytes) {
  Sha256 s;
  s.add(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
  return s.hex();
}

std::string sha256_of_file(const std::string& path, std::uint64_t* size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot read {}", path));
  Sha256 s;
  std::vector<char> buf(1 << 20);
  std::uint64_t n = 0;
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const std::streamsize got = in.gcount();
    if (got <= 0) break;
    s.add(reinterpret_cast<const unsigned char*>(buf.data()), static_cast<std::size_t>(got));
    n += static_cast<std::uint64_t>(got);
  }
  if (in.bad()) throw std::runtime_error(fmt::format("cannot read {}", path));
  if (size) *size = n;
  return s.hex();
}

RestartSeal write_restart_seal(const std::string& restart, int nprocs,
                               const std::array<int, 3>& procgrid) {
  RestartSeal seal;
  seal.sha256 = sha256_of_file(restart, &seal.size);
  seal.nprocs = nprocs;
  seal.procgrid = procgrid;
  const std::string path = seal_path(restart), tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << "# fdem restart seal (docs/fix_fdem_restart.md)\n"
        << "size " << seal.size << "\n"
        << "sha256 " << seal.sha256 << "\n"
        << "nprocs " << seal.nprocs << "\n"
        << "procgrid " << procgrid[0] << " " << procgrid[1] << " " << procgrid[2] << "\n";
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", tmp));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(fmt::format("cannot rename {} to {}", tmp, path));
  return seal;
}

namespace {

// A count written by write_restart_seal: decimal digits only. istream's >> would take
// "-1" into an unsigned as 2^64 - 1, and "2x" as 2.
template <class Int>
bool read_count(std::istringstream& row, Int& value) {
  std::string token;
  if (!(row >> token)) return false;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size() && token[0] != '-' &&
         token[0] != '+';
}

// The seal at `path`, or what is wrong with it. Every key is there once: a seal is
// written whole by write_restart_seal, so anything else was made or changed by hand.
std::string read_seal(const std::string& path, RestartSeal& seal) {
  std::ifstream in(path);
  if (!in) return "cannot be read";
  std::string line;
  std::set<std::string> seen;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::string key;
    row >> key;
    bool ok = true;
    if (key == "size") {
      ok = read_count(row, seal.size);
    } else if (key == "sha256") {
      ok = static_cast<bool>(row >> seal.sha256) && seal.sha256.size() == 64 &&
           seal.sha256.find_first_not_of("0123456789abcdef") == std::string::npos;
    } else if (key == "nprocs") {
      ok = read_count(row, seal.nprocs) && seal.nprocs > 0;
    } else if (key == "procgrid") {
      for (int& n : seal.procgrid) ok = ok && read_count(row, n) && n > 0;
    } else {
      ok = false;
    }
    std::string extra;
    if (!ok || (row >> extra)) return fmt::format("line {} is not a seal line: '{}'", lineno, line);
    if (!seen.insert(key).second) return fmt::format("line {} gives '{}' a second time", lineno, key);
  }
  for (const char* key : {"size", "sha256", "nprocs", "procgrid"})
    if (!seen.count(key)) return fmt::format("records no '{}'", key);
  if (seal.procgrid[0] * seal.procgrid[1] * seal.procgrid[2] != seal.nprocs)
    return fmt::format("records a processor grid {} by {} by {} that is not its {} ranks",
                       seal.procgrid[0], seal.procgrid[1], seal.procgrid[2], seal.nprocs);
  return "";
}

}  // namespace

std::string restart_seal_problem(const std::string& restart, RestartSeal* seal_out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(restart, ec))
    return fmt::format("restart file {} does not exist", restart);
  if (!fs::is_regular_file(restart, ec))
    return fmt::format("restart file {} is not a regular file", restart);
  const std::string path = seal_path(restart);
  if (!fs::exists(path, ec))
    return fmt::format("restart file {} has no seal {} (the restart was not completed, or "
                       "was written before restart files were sealed): it cannot be checked "
                       "and is not read (a file known to be whole can be sealed with "
                       "`echo 'fdem/seal_restart {}' | liggghts_fdem -log none`)",
                       restart, path, restart);
  RestartSeal seal;
  if (const std::string bad = read_seal(path, seal); !bad.empty())
    return fmt::format("the seal {} of restart file {} {}", path, restart, bad);
  if (seal_out) *seal_out = seal;
  const std::uint64_t size = fs::file_size(restart, ec);
  if (ec) return fmt::format("restart file {} cannot be read ({})", restart, ec.message());
  if (size != seal.size)
    return fmt::format("restart file {} is {} bytes, its seal {} records {}: the file is {}",
                       restart, size, path, seal.size,
                       size == 0 ? "empty" : size < seal.size ? "truncated" : "longer than written");
  std::string sum;
  try {
    sum = sha256_of_file(restart);
  } catch (const std::exception& e) {
    return fmt::format("restart file {}: {}", restart, e.what());
  }
  if (sum != seal.sha256)
    return fmt::format("restart file {} has the size its seal {} records ({} bytes) but not its "
                       "SHA-256 ({}, recorded {}): its contents were changed or damaged",
                       restart, path, size, sum, seal.sha256);
  return "";
}

}  // namespace fdem
