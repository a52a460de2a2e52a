#pragma once
// What a block of LIGGGHTS output diverted to a side log still owes the main log
// (fdem/run_blocks, docs/fdem_run_blocks.md): the lines a reader of the main log must not
// miss, and the block's last thermo row, so that the main log shows one row per block.
#include <string>
#include <string_view>
#include <vector>

namespace fdem {

class BlockLogFilter {
 public:
  // Feeds `text` as written (any split into chunks); returns the complete lines the main
  // log must get: errors, warnings (each distinct one once) and the project's "fdem:"
  // messages, in order, each with its newline.
  std::vector<std::string> feed(std::string_view text);
  // The newest thermo header line (first word "Step") and the newest row below it with
  // as many words, "" if none yet; both without their newline.
  const std::string& thermo_header() const { return header_; }
  const std::string& last_thermo_row() const { return row_; }

 private:
  void take(const std::string& line, std::vector<std::string>& out);
  std::string partial_;
  std::string header_, row_;
  std::vector<std::string> warnings_seen_;
};

// True for a line the main log must get whatever is diverted: "ERROR...", "WARNING..."
// (LIGGGHTS's error and warning prefixes) and "fdem:" (the project's messages).
bool must_reach_main_log(std::string_view line);

}  // namespace fdem
