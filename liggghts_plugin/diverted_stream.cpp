#include "liggghts_plugin/diverted_stream.h"

#include <stdexcept>

namespace fdem {

namespace {

ssize_t write_diverted(void* cookie, const char* data, size_t size) {
  auto* s = static_cast<DivertedStream::State*>(cookie);
  if (s->side) std::fwrite(data, 1, size, s->side);
  for (const std::string& line : s->filter.feed({data, size}))
    if (s->original) std::fputs(line.c_str(), s->original);
  // An error is followed by MPI_Abort or exit: what it wrote must be out now.
  if (s->side) std::fflush(s->side);
  if (s->original) std::fflush(s->original);
  return static_cast<ssize_t>(size);
}

int close_diverted(void* cookie) {
  static_cast<DivertedStream::State*>(cookie)->closed = true;
  return 0;
}

}  // namespace

DivertedStream::DivertedStream(std::FILE* original, std::FILE* side)
    : state_(new State{original, side, {}}) {
  cookie_io_functions_t io{};
  io.write = write_diverted;
  io.close = close_diverted;
  stream_ = fopencookie(state_.get(), "w", io);
  if (!stream_) throw std::runtime_error("fopencookie failed");
  // Line-buffered: the side log can be followed while the block runs.
  std::setvbuf(stream_, nullptr, _IOLBF, 0);
}

DivertedStream::~DivertedStream() {
  // LIGGGHTS's Error::all closes lmp->logfile before exit(): the stream may be gone.
  if (!state_->closed) std::fclose(stream_);
}

}  // namespace fdem
