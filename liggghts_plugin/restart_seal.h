#pragma once
// The seal of a restart file: FILE.sum beside FILE, written once FILE is complete, with
// FILE's size and the SHA-256 of its whole contents, and the MPI ranks and processor grid
// of the run that wrote it (docs/fix_fdem_restart.md, "Integrity"). LAMMPS's read_restart
// trusts its file: an empty or truncated file hangs it in MPI_Bcast or crashes it, and
// changed bytes are read as data. The seal is checked before read_restart
// (fdem/check_restart), and by input_scripts/run_study.sh before it resumes from a file
// (the format is plain text: `stat -c %s` and `sha256sum` check it).
//
// FILE.sum:
//   # fdem restart seal (docs/fix_fdem_restart.md)
//   size 1234567
//   sha256 <64 hex digits>
//   nprocs 2
//   procgrid 2 1 1
// LIGGGHTS-free.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace fdem {

// SHA-256 of a byte string / of a file's whole contents (lower-case hex). The file
// version throws std::runtime_error naming the file if it cannot be read.
std::string sha256_hex(const std::string& bytes);
std::string sha256_of_file(const std::string& path, std::uint64_t* size = nullptr);

struct RestartSeal {
  std::uint64_t size = 0;
  std::string sha256;
  int nprocs = 0;
  std::array<int, 3> procgrid = {0, 0, 0};
};

// The seal's path for a restart file.
inline std::string seal_path(const std::string& restart) { return restart + ".sum"; }

// Computes the seal of `restart` and writes it to FILE.sum (as FILE.sum.tmp, renamed:
// a seal under its name is complete). Throws std::runtime_error naming the file.
RestartSeal write_restart_seal(const std::string& restart, int nprocs,
                               const std::array<int, 3>& procgrid);

// What is wrong with `restart` against its seal, in one sentence naming the file ("" if
// nothing: it exists, has a seal, and its size and SHA-256 are the seal's). `seal`, when
// given, receives the seal read (if it could be read).
std::string restart_seal_problem(const std::string& restart, RestartSeal* seal = nullptr);

}  // namespace fdem
