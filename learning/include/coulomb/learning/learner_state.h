#pragma once
// A learner's checkpoint as text: one "key value value ..." line per entry, every number
// written so that it reads back bit for bit, so a resumed run continues exactly.
#include <map>
#include <random>
#include <string>
#include <vector>

namespace coulomb {

class LearnerState {
 public:
  void put(const std::string& key, const std::vector<double>& values);
  void put(const std::string& key, double value) { put(key, std::vector<double>{value}); }
  void put(const std::string& key, const std::mt19937_64& rng);
  std::string text() const;

  // Throws ConfigError(source, line) for a malformed line.
  static LearnerState parse(const std::string& text, const std::string& source);
  // Throws ConfigError naming the key, at its line (a missing key: after the last line), when
  // it is missing, malformed or has another length (-1: any).
  std::vector<double> get(const std::string& key, long expected = -1) const;
  double get_one(const std::string& key) const { return get(key, 1)[0]; }
  void get(const std::string& key, std::mt19937_64& rng) const;

 private:
  int line_of(const std::string& key) const;

  std::string source_;
  std::map<std::string, std::string> lines_;
  std::map<std::string, int> line_of_;  // where each key was read, for errors
  int line_count_{0};
};

}  // namespace coulomb
