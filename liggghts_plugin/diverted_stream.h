#pragma once
// A FILE* that sends what is written to it to a side file and passes on to the original
// stream only the lines its reader must not miss (BlockLogFilter): LIGGGHTS writes its
// output through lmp->screen and lmp->logfile, so fdem/run_blocks swaps those for
// diverted streams while a block runs. glibc's fopencookie().
#include <cstdio>
#include <memory>

#include "liggghts_plugin/block_log_filter.h"

namespace fdem {

class DivertedStream {
 public:
  // `original` gets the filtered lines, `side` everything; either may be null.
  DivertedStream(std::FILE* original, std::FILE* side);
  // Closes the diverted stream (which flushes it); the original and side stay open.
  ~DivertedStream();
  DivertedStream(const DivertedStream&) = delete;
  DivertedStream& operator=(const DivertedStream&) = delete;

  std::FILE* stream() const { return stream_; }
  const BlockLogFilter& filter() const { return state_->filter; }

  struct State {
    std::FILE* original;
    std::FILE* side;
    BlockLogFilter filter;
    bool closed = false;
  };

 private:
  std::unique_ptr<State> state_;
  std::FILE* stream_ = nullptr;
};

}  // namespace fdem
