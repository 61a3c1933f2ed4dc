#include "coulomb/learning/learner_state.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "coulomb/core/errors.h"
#include "coulomb/core/number_text.h"

namespace coulomb {

void LearnerState::put(const std::string& key, const std::vector<double>& values) {
  std::string line;
  for (double v : values) line += (line.empty() ? "" : " ") + exact_number_text(v);
  lines_[key] = line;
}

void LearnerState::put(const std::string& key, const std::mt19937_64& rng) {
  std::ostringstream s;
  s << rng;
  lines_[key] = "rng " + s.str();
}

std::string LearnerState::text() const {
  std::string out;
  for (const auto& [key, line] : lines_) out += key + " " + line + "\n";
  return out;
}

LearnerState LearnerState::parse(const std::string& text, const std::string& source) {
  LearnerState s;
  s.source_ = source;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const auto space = line.find(' ');
    const std::string key = line.substr(0, space);
    if (key.empty() || !s.lines_.emplace(key, space == std::string::npos ? "" : line.substr(space + 1)).second)
      throw ConfigError(source, number, "malformed or repeated learner state line '" + key + "'");
    s.line_of_[key] = number;
    s.line_count_ = number;
  }
  return s;
}

int LearnerState::line_of(const std::string& key) const {
  const auto it = line_of_.find(key);
  // A missing entry is reported at the end of the text, where it would have been.
  return it != line_of_.end() ? it->second : line_count_ + 1;
}

std::vector<double> LearnerState::get(const std::string& key, long expected) const {
  const auto it = lines_.find(key);
  if (it == lines_.end()) throw ConfigError(source_, line_of(key), "learner state has no '" + key + "'");
  std::vector<double> values;
  std::istringstream in(it->second);
  for (std::string word; in >> word;) {
    const std::optional<double> v = strict_decimal(word);
    if (!v)
      throw ConfigError(source_, line_of(key), "malformed or non-finite number '" + word + "' in learner state '" + key + "'");
    values.push_back(*v);
  }
  if (expected >= 0 && static_cast<long>(values.size()) != expected)
    throw ConfigError(source_, line_of(key), "learner state '" + key + "' has " + std::to_string(values.size()) +
                                                 " values, expected " + std::to_string(expected));
  return values;
}

void LearnerState::get(const std::string& key, std::mt19937_64& rng) const {
  const auto it = lines_.find(key);
  if (it == lines_.end() || it->second.rfind("rng ", 0) != 0)
    throw ConfigError(source_, line_of(key), "learner state has no generator '" + key + "'");
  std::istringstream in(it->second.substr(4));
  in >> rng;
  if (in.fail()) throw ConfigError(source_, line_of(key), "malformed generator state '" + key + "'");
}

}  // namespace coulomb
