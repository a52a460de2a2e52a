#include "fourier_gen/cli_output.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "fourier_gen/limits.h"

namespace fdem::cli {

namespace {

// The number in `s`, or an error message.
bool parse_number(const std::string& s, double& v, std::string& error) {
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') {
    error = fmt::format("'{}' is not a number", s);
    return false;
  }
  if (!std::isfinite(v) || errno == ERANGE) {
    error = fmt::format("{} is not a finite number of a usable size", s);
    return false;
  }
  return true;
}

// A validator of one number: the text must parse (parse_number), then `check(text, value)`
// says what is wrong with the value (empty if nothing), so that every numeric option
// refuses bad text with the same words.
CLI::Validator number_validator(std::function<std::string(const std::string&, double)> check,
                                const std::string& description, const std::string& name) {
  return CLI::Validator(
      [check = std::move(check)](std::string& s) -> std::string {
        double v = 0;
        std::string error;
        if (!parse_number(s, v, error)) return error;
        return check(s, v);
      },
      description, name);
}

}  // namespace

CLI::Validator output_file() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        try {
          check_output_file(path);
        } catch (const std::exception& e) {
          return e.what();
        }
        return {};
      },
      "OUTPUT", "output file");
}

CLI::Validator length_m() {
  return number_validator(
      [](const std::string& s, double v) -> std::string {
        if (!(v >= limits::kMinLength && v <= limits::kMaxLength))
          return fmt::format("{} m is not a physical length here: need {:g} m <= value <= {:g} m", s,
                             limits::kMinLength, limits::kMaxLength);
        return {};
      },
      fmt::format("LENGTH in [{:g}, {:g}] m", limits::kMinLength, limits::kMaxLength), "length");
}

CLI::Validator length_m_or_zero() {
  return number_validator(
      [](const std::string& s, double v) -> std::string {
        if (v != 0.0 && !(v >= limits::kMinLength && v <= limits::kMaxLength))
          return fmt::format("{} m is not a physical length here: need 0 (automatic) or {:g} m <= value <= {:g} m", s,
                             limits::kMinLength, limits::kMaxLength);
        return {};
      },
      fmt::format("0 or LENGTH in [{:g}, {:g}] m", limits::kMinLength, limits::kMaxLength), "length_or_zero");
}

CLI::Validator positive(const std::string& unit) {
  return number_validator(
      [unit](const std::string& s, double v) -> std::string {
        if (!(v > 0.0)) return fmt::format("{}{} must be > 0", s, unit.empty() ? "" : " " + unit);
        return {};
      },
      "POSITIVE", "positive");
}

CLI::Validator non_negative() {
  return number_validator(
      [](const std::string& s, double v) -> std::string {
        if (!(v >= 0.0)) return fmt::format("{} must be >= 0", s);
        return {};
      },
      "NONNEGATIVE", "non_negative");
}

CLI::Validator finite_number() {
  return number_validator([](const std::string&, double) { return std::string(); }, "NUMBER", "finite_number");
}

CLI::Validator count_up_to(int max, const std::string& why) {
  return CLI::Validator(
      [max, why](std::string& s) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(s.c_str(), &end, 10);
        if (s.empty() || *end != '\0') return fmt::format("'{}' is not a whole number", s);
        if (errno == ERANGE || v < 1 || v > max)
          return fmt::format("{} is outside 1..{} ({})", s, max, why);
        return {};
      },
      fmt::format("INT in [1, {}]", max), "count");
}

CLI::Validator seed() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        bool fits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
        if (fits) {
          errno = 0;
          std::strtoull(s.c_str(), nullptr, 10);
          fits = errno != ERANGE;
        }
        if (fits) return {};
        return fmt::format("'{}' is not a seed: need a whole number in 0..{}", s,
                           std::numeric_limits<std::uint64_t>::max());
      },
      "INT in [0, 2^64-1]", "seed");
}

void refuse_output_over_input(const std::vector<OptionFile>& inputs, const std::vector<OptionFile>& outputs) {
  for (const OptionFile& out : outputs)
    for (const OptionFile& in : inputs) {
      std::error_code ec;  // a path that does not exist is no input's file
      if (out.path.empty() || in.path.empty() || !std::filesystem::equivalent(in.path, out.path, ec)) continue;
      throw CLI::ValidationError(
          out.option, fmt::format("{} is the same file as the input {} {}; refusing to overwrite the input (write "
                                  "the output elsewhere)", out.path, in.option, in.path));
    }
}

}  // namespace fdem::cli
