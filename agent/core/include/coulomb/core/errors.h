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
  static std::string format(const std::string& file, int line, const std::string& message) {
    return file + ":" + std::to_string(line) + ": " + message;
  }
  std::string file_;
  int line_;
};

}  // namespace coulomb
