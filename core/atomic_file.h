#pragma once
// Write-then-rename, so a reader never sees a half-written output file and a failed
// run leaves no file behind (style.md: "nothing is half-written").
#include <functional>
#include <ostream>
#include <string>

namespace fdem {

// Calls `write` on a stream to a temporary file next to `path`, then renames it onto
// `path`. If `write` throws or the stream fails, the temporary file is removed and the
// exception (std::runtime_error naming the path for I/O failures) propagates.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace fdem
