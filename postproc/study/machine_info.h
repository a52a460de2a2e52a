#pragma once
// A one-line description of the machine for the report: CPU model and core counts from
// /proc/cpuinfo, plus the cores this process may use (what `nproc` prints).
#include <string>

namespace fdem::study {

// Parses cpuinfo text: "<model name> (<N> logical CPUs)". Empty text gives "unknown CPU".
std::string describe_cpuinfo(const std::string& cpuinfo_text);

// describe_cpuinfo(/proc/cpuinfo) + ", nproc = <n>".
std::string describe_this_machine();

}  // namespace fdem::study
