#pragma once
// Write-then-rename, so a reader never sees a half-written output file and a failed
// run leaves no file behind (docs/formats.md "Conventions of every file"). Every output file of
// fourier_gen and fdem_reduce goes through here (docs/reliability.md).
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace fdem {

// Throws std::runtime_error naming the path unless `path` can be (re)placed by a
// regular file: its parent folder must exist and be a folder, and an existing `path`
// must be a regular file or a symbolic link to one. A FIFO, a device (/dev/full,
// /dev/stdout), a socket, a folder or a dangling link is refused, never replaced.
void check_output_file(const std::string& path);

// The file that an atomic write of `path` replaces: `path` itself, or for a symbolic
// link to a regular file the file it points to (the link is kept). Runs
// check_output_file() first.
std::string output_file_target(const std::string& path);

// Calls `write` on a stream to a temporary file next to `path`, then renames it onto
// `path`. If `write` throws or the stream fails, the temporary file is removed and the
// exception (std::runtime_error naming the path for I/O failures) propagates.
// The target is checked with check_output_file() before anything is written.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// The same for writers that need a file name (VTK, gnuplot): `write` creates the
// temporary file whose name it is given (`path`.tmpPID`suffix`); it is renamed onto
// `path` if `write` returns and the file exists, removed otherwise.
void write_file_atomically_via(const std::string& path, const std::function<void(const std::string& tmp)>& write,
                               const std::string& suffix = "");

// All-or-nothing output of several files: add() stages each text, commit() checks every
// target, writes every temporary file and only then renames them all into place, so a
// failure before the renames leaves none of the files written or changed. Staged files
// that were not committed are never written; temporaries are removed on failure.
class AtomicFileSet {
 public:
  void add(const std::string& path, std::string text);
  void commit();
  std::size_t size() const { return files_.size(); }

 private:
  std::vector<std::pair<std::string, std::string>> files_;
};

}  // namespace fdem
