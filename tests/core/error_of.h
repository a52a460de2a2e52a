#pragma once
// For the tests that check what an error says (file, line, value).
#include <exception>
#include <functional>
#include <string>

namespace fdem::test {

// The what() of the std::exception `f` throws ("" if it throws none).
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace fdem::test
