#include "run_records.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include "coulomb/core/atomic_write.h"
#include "coulomb/core/errors.h"
#include "coulomb/core/number_text.h"

namespace coulomb {

std::string checkpoint_row(const EvaluationRecord& r) {
  std::string row = std::to_string(r.index) + "," + std::to_string(r.generation) + "," + exact_number_text(r.fitness) + ",";
  for (std::size_t k = 0; k < r.z.size(); ++k) row += (k ? ";" : "") + exact_number_text(r.z[k]);
  return row + "\n";
}

std::string metrics_row(const EvaluationRecord& r, double best_fitness_so_far) {
  return std::to_string(r.index) + "," + std::to_string(r.generation) + "," + exact_number_text(r.fitness) + "," +
         exact_number_text(-r.fitness) + "," + exact_number_text(-best_fitness_so_far) + "\n";
}

std::string printable(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (text.size() > 40) out += "...";
  return out;
}

double parse_exact(const std::string& text, const std::string& path, int line) {
  const std::optional<double> v = strict_decimal(text);
  if (!v) throw ConfigError(path, line, "malformed number '" + printable(text) + "' in checkpoint");
  return *v;
}

int parse_count(const std::string& text, const std::string& path, int line) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos)
    throw ConfigError(path, line, "'" + printable(text) + "' is not a count in checkpoint");
  return std::stoi(text);
}

std::vector<EvaluationRecord> parse_checkpoint(const std::string& text, const std::string& path, bool& torn) {
  if (text.rfind(kCheckpointHeader, 0) != 0)
    throw ConfigError(path, 1, std::string("not a checkpoint (expected the header '") + kCheckpointHeader + "')");
  torn = text.back() != '\n';
  std::vector<EvaluationRecord> records;
  std::stringstream lines(text);
  std::string line;
  int number = 0;
  const std::size_t complete = torn ? std::count(text.begin(), text.end(), '\n') : static_cast<std::size_t>(-1);
  while (std::getline(lines, line)) {
    ++number;
    if (static_cast<std::size_t>(number) > complete) break;  // the torn tail
    if (number == 1) continue;                                // header
    std::stringstream row(line);
    std::string index, generation, fitness, z;
    if (!std::getline(row, index, ',') || !std::getline(row, generation, ',') || !std::getline(row, fitness, ',') ||
        !std::getline(row, z))
      throw ConfigError(path, number, "malformed checkpoint row");
    EvaluationRecord r;
    r.index = parse_count(index, path, number);
    r.generation = parse_count(generation, path, number);
    r.fitness = parse_exact(fitness, path, number);
    std::stringstream zs(z);
    for (std::string v; std::getline(zs, v, ';');) r.z.push_back(parse_exact(v, path, number));
    if (r.index != static_cast<int>(records.size())) throw ConfigError(path, number, "checkpoint rows out of order");
    if (!records.empty() && r.z.size() != records.front().z.size())
      throw ConfigError(path, number, "checkpoint row has another number of coordinates");
    records.push_back(std::move(r));
  }
  return records;
}

std::vector<EvaluationRecord> read_checkpoint(const std::string& path, bool& torn) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, "cannot open the checkpoint of the run to resume");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_checkpoint(text, path, torn);
}

std::string reevaluation_row(int evaluation, double fitness) {
  return (evaluation == kStartingTheta ? std::string("start") : std::to_string(evaluation)) + "," + exact_number_text(fitness) + "\n";
}

std::map<int, double> read_reevaluations(const std::string& path) {
  std::map<int, double> done;
  std::ifstream in(path, std::ios::binary);
  if (!in) return done;  // none played yet
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.rfind(kReevaluationHeader, 0) != 0)
    throw ConfigError(path, 1, std::string("not a re-evaluation record (expected the header '") + kReevaluationHeader + "')");
  std::stringstream lines(text);
  const std::size_t complete = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  std::string line;
  for (std::size_t number = 1; std::getline(lines, line) && number <= complete; ++number) {
    if (number == 1) continue;  // header
    const std::size_t comma = line.find(',');
    const int at = static_cast<int>(number);
    try {
      if (comma == std::string::npos) throw ConfigError(path, at, "no comma");
      const std::string evaluation = line.substr(0, comma);
      done[evaluation == "start" ? kStartingTheta : parse_count(evaluation, path, at)] = parse_exact(line.substr(comma + 1), path, at);
    } catch (const ConfigError&) {
      throw ConfigError(path, at, "not a re-evaluation record (evaluation,fitness)");
    }
  }
  return done;
}

ReplayRecord::ReplayRecord(std::string path) : path_(std::move(path)), done_(read_reevaluations(path_)) {
  std::ifstream in(path_, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // A run killed mid-row leaves a last line without its newline (read_reevaluations skipped
  // it): cut it before rows are appended.
  if (text.empty()) write_file_atomically(path_, kReevaluationHeader);
  else if (text.back() != '\n') write_file_atomically(path_, text.substr(0, text.rfind('\n') + 1));
}

double ReplayRecord::fitness(int evaluation, const std::function<double()>& play) {
  auto found = done_.find(evaluation);
  if (found == done_.end()) {
    const double f = play();
    std::ofstream(path_, std::ios::app) << reevaluation_row(evaluation, f) << std::flush;
    found = done_.emplace(evaluation, f).first;
  }
  return found->second;
}

}  // namespace coulomb
