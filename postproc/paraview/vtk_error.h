#pragma once
// VTK reports a reader's or parser's errors by printing them, not by a return value that
// every path sets (vtkXMLPolyDataReader keeps GetErrorCode() 0 for a missing or cut
// file). An observer of the object's ErrorEvent keeps the message instead, for the
// caller's own error, and VTK then prints nothing.
#include <vtkCommand.h>

#include <cctype>
#include <string>

namespace fdem {

class KeepVtkError : public vtkCommand {
 public:
  static KeepVtkError* New() { return new KeepVtkError; }
  void Execute(vtkObject*, unsigned long, void* data) override {
    if (!data) return;
    const std::string m = static_cast<const char*>(data);
    // VTK's text starts with the object's class and address; the parser's own words
    // start at "Error parsing XML" when there are some.
    const auto at = m.find("Error parsing XML");
    message = at == std::string::npos ? m : m.substr(at);
    while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back()))) message.pop_back();
  }
  std::string message;
};

}  // namespace fdem
