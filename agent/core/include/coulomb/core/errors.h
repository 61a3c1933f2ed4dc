#pragma once
// Errors split as in BehaviorTree.CPP: ConfigError is bad data from outside (a file, a
// snapshot) and always names file and line; std::logic_error is a bug in coulomb itself.
#include <stdexcept>
#include <string>

namespace coulomb {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, const std::string& message)
      : std::runtime_error(format(file, line, message)), file_(std::move(file)), line_(line) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  // Line 0: the file as a whole (it cannot be opened, it is not a file): no line to name.
  static std::string format(const std::string& file, int line, const std::string& message) {
    return file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message;
  }
  std::string file_;
  int line_;
};

}  // namespace coulomb
