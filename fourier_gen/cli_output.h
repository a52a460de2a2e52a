#pragma once
// Option checks shared by the subcommands: outputs that may be (re)placed (the same
// check the atomic writer makes again before renaming, core/atomic_file.h), physical
// lengths, positive numbers and counts, each with a short message naming the value.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace fdem::cli {

// An output file: its folder exists and an existing file there is a regular file
// (check_output_file); refuses FIFOs, devices, folders before any work is done.
CLI::Validator output_file();

// A length in metres in [limits::kMinLength, limits::kMaxLength].
CLI::Validator length_m();
// The same, or 0 (meaning "chosen automatically").
CLI::Validator length_m_or_zero();
// A finite number > 0 (`what` names the unit in the message, e.g. "kg/m^3").
CLI::Validator positive(const std::string& unit);
// A finite number >= 0.
CLI::Validator non_negative();
// Any finite number.
CLI::Validator finite_number();
// An integer count in [1, max].
CLI::Validator count_up_to(int max, const std::string& why);

// A seed: a whole number in 0..2^64-1 (std::uint64_t), digits only. CLI11 itself reads
// "-1" and "99999999999999999999" as 2^64-1 without a word.
CLI::Validator seed();

// A file a subcommand reads or writes, with the option that names it (for messages).
struct OptionFile {
  std::string option, path;
};

// Throws CLI::ValidationError naming both options and the file if an output is a file
// that an input is read from: the same path, another spelling of it, a symbolic link to
// it or a hard link (std::filesystem::equivalent). The output would replace the user's
// input. An output that does not exist yet cannot be an input; empty paths (options not
// given) are skipped.
void refuse_output_over_input(const std::vector<OptionFile>& inputs, const std::vector<OptionFile>& outputs);

}  // namespace fdem::cli
