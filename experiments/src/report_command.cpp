#include "report_command.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>
#include <sodium.h>

#include "coulomb/bundle/manifest.h"
#include "coulomb/core/atomic_write.h"
#include "coulomb/core/errors.h"
#include "coulomb/core/xml_file.h"

namespace coulomb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Every text of the folder's files reaches the page through this: a team named "<script>"
// is shown, never run.
std::string esc(const std::string& text) { return xml_escape(text); }

// Standard base64 (libsodium's), for the data: URI of the figure and the scripts' CSP hashes.
std::string base64(const unsigned char* bytes, std::size_t size) {
  std::string out(sodium_base64_encoded_len(size, sodium_base64_VARIANT_ORIGINAL), '\0');
  sodium_bin2base64(out.data(), out.size(), bytes, size, sodium_base64_VARIANT_ORIGINAL);
  out.resize(out.size() - 1);  // its terminating NUL
  return out;
}
std::string base64(const std::string& bytes) {
  return base64(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
}

std::string number(double v, const char* format = "%.4g") {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string text_of(const json& j) {
  if (j.is_string()) return j.get<std::string>();
  if (j.is_null()) return "-";
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

// The files of the folder with these endings, sorted (regular files only: a link could lead
// out of the folder).
std::vector<fs::path> files_ending(const std::string& dir, const std::vector<std::string>& endings) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file(ec) || entry.is_symlink(ec)) continue;
    const std::string name = entry.path().filename().string();
    for (const std::string& e : endings)
      if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The first `n` lines of `text`, each cut to 1 KiB: what is parsed of a hostile file.
std::vector<std::string> head_lines(const std::string& text, std::size_t n) {
  std::vector<std::string> lines;
  std::size_t from = 0;
  while (lines.size() < n && from < text.size()) {
    const std::size_t end = std::min(text.find('\n', from), text.size());
    lines.push_back(text.substr(from, std::min<std::size_t>(end - from, 1024)));
    from = end + 1;
  }
  return lines;
}

// `text` holds `before`, then a field, then `after` (searched from the field on): the field.
std::optional<std::string> field_between(const std::string& text, const std::string& before, const std::string& after,
                                         std::size_t& at) {
  const std::size_t start = text.find(before, at);
  if (start == std::string::npos) return std::nullopt;
  const std::size_t from = start + before.size();
  const std::size_t end = text.find(after, from);
  if (end == std::string::npos) return std::nullopt;
  at = end + after.size();
  return text.substr(from, end - from);
}

// One evaluation report (coulomb evaluate's text) as a table row; "" when it is a league or
// not in the form evaluate writes (then it is shown as it is). Parsed by search, not a regex:
// libstdc++'s regex recurses per character and a hostile line would overflow the stack.
std::string evaluation_html(const fs::path& file) {
  const std::vector<std::string> lines = head_lines(read_bundle_file(file.string()), 3);
  if (lines.size() < 3) return "";
  std::size_t at = 0;
  const auto candidate = field_between(lines[0], "", " (candidate) vs ", at);
  const auto baseline = field_between(lines[0], "", " (baseline): ", at);
  const auto matches = field_between(lines[0], "", " matches of ", at);
  const auto minutes = field_between(lines[0], "", " min, seeds ", at);
  const auto seeds = field_between(lines[0], "", ", sides swapped", at);
  at = 0;
  const auto wins = field_between(lines[1], "wins ", "  draws ", at);
  const auto draws = field_between(lines[1], "", "  losses ", at);
  const std::string losses = at <= lines[1].size() ? lines[1].substr(at) : "";
  at = 0;
  const auto mean = field_between(lines[2], "mean goal difference ", "  95% bootstrap interval [", at);
  const auto low = field_between(lines[2], "", ", ", at);
  const auto high = field_between(lines[2], "", "]", at);
  if (!candidate || !baseline || !matches || !minutes || !seeds || !wins || !draws || losses.empty() || !mean || !low || !high)
    return "";
  std::ostringstream out;
  out << "<tr><td>" << esc(file.filename().string()) << "</td><td>" << esc(*candidate) << "</td><td>" << esc(*baseline)
      << "</td><td>" << esc(*matches) << " × " << esc(*minutes) << " min</td><td>" << esc(*seeds) << "</td><td>" << esc(*wins)
      << "–" << esc(*draws) << "–" << esc(losses) << "</td><td class=\"num\">" << esc(*mean) << "</td><td>[" << esc(*low)
      << ", " << esc(*high) << "]</td></tr>\n";
  return out.str();
}

// JSON nested deeper than this is refused before it is parsed: nlohmann's parser, copies and
// dump recurse per level.
constexpr int kMaxJsonDepth = 64;

bool nested_within(const std::string& text, int limit) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      if (++depth > limit) return false;
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return true;
}

// A link from the page's folder to `file`, each part percent-encoded where it must be.
std::string link_to(const fs::path& file, const fs::path& page_dir) {
  std::error_code ec;
  fs::path rel = fs::relative(fs::absolute(file), fs::absolute(page_dir), ec);
  if (ec || rel.empty()) rel = fs::absolute(file);
  std::string href;
  for (unsigned char c : rel.generic_string()) {
    if (std::isalnum(c) || c == '.' || c == '-' || c == '_' || c == '/') href += static_cast<char>(c);
    else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      href += buf;
    }
  }
  return href;
}

// The page's two scripts, allowed by their hashes alone: no other script can run in it.
constexpr const char* kErrorScript = "window.onerror=function(m){document.body.dataset.errors+=m+';'};";
constexpr const char* kFiguresScript =
    "window.addEventListener('load',function(){var s=document.querySelectorAll('img.figure'),n=0;"
    "s.forEach(function(i){if(i.complete&&i.naturalWidth>0)n++;});document.body.dataset.figures=n+' of '+s.length;});";

std::string csp_hash(const std::string& script) {
  unsigned char digest[crypto_hash_sha256_BYTES];
  crypto_hash_sha256(digest, reinterpret_cast<const unsigned char*>(script.data()), script.size());
  return "'sha256-" + base64(digest, sizeof digest) + "'";
}

// The page's head, its content policy and its error hook; the body is open after it.
std::string page_head(const std::string& title) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
    << "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; style-src 'unsafe-inline'; "
       "script-src " << csp_hash(kErrorScript) << " " << csp_hash(kFiguresScript) << "; base-uri 'none'; form-action 'none'\">\n"
    << "<title>" << esc(title) << "</title>\n<style>\n"
    << "body{font-family:sans-serif;margin:2em;max-width:70em}table{border-collapse:collapse;margin:.5em 0}"
       "td,th{border:1px solid #bbb;padding:.2em .6em;text-align:left}td.num{text-align:right}"
       "pre{background:#f4f4f4;padding:.6em;overflow:auto}img.figure{max-width:100%;border:1px solid #ddd}\n"
    << "</style></head>\n<body data-errors=\"\">\n"
    << "<script>" << kErrorScript << "</script>\n"
    << "<h1>" << esc(title) << "</h1>\n";
  return h.str();
}

// A JSON file of the folder, bounded in depth like summary.json.
json folder_json(const std::string& path) {
  const std::string text = read_bundle_file(path);
  if (!nested_within(text, kMaxJsonDepth)) throw ConfigError(path, 0, "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw ConfigError(path, 0, "not a JSON object");
  return j;
}

double number_or_nan(const json& j) { return j.is_number() ? j.get<double>() : NAN; }

// A folder's evaluations beyond this many are listed by name only; the page stays bounded.
constexpr std::size_t kMaxEvaluations = 32;
constexpr std::size_t kMaxShownText = 64 * 1024;  // of a report shown as it is
constexpr std::size_t kMaxReplays = 256;
constexpr std::size_t kMaxSweepRows = 512;

}  // namespace

std::string run_report_html(const std::string& dir, const std::string& page_dir) {
  const std::string summary_path = dir + "/summary.json";
  const std::string summary_text = read_bundle_file(summary_path);
  if (!nested_within(summary_text, kMaxJsonDepth))
    throw ConfigError(summary_path, 0, "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  const json summary = json::parse(summary_text, nullptr, false);
  if (summary.is_discarded() || !summary.is_object()) throw ConfigError(summary_path, 0, "not a run's summary (JSON object)");

  std::ostringstream h;
  const std::string title = "coulomb run: " + text_of(summary.value("experiment", json("?")));
  h << page_head(title) << "<table>\n";
  for (const char* key : {"experiment_file", "learner", "budget", "evaluations", "learner_seed", "training_seeds",
                          "matches_per_evaluation", "minutes_per_match", "start_team", "opponents", "best_mean_goal_difference", "best_mean_start_advantage", "starts",
                          "git_commit"})
    if (summary.contains(key)) h << "<tr><th>" << key << "</th><td>" << esc(text_of(summary[key])) << "</td></tr>\n";
  h << "</table>\n";

  h << "<h2>Learning curve</h2>\n";
  const std::string curve = dir + "/learning-curve.svg";
  if (fs::is_regular_file(fs::symlink_status(curve))) {
    // As an image, the SVG's own scripts never run.
    h << "<img class=\"figure\" alt=\"learning curve\" src=\"data:image/svg+xml;base64," << base64(read_bundle_file(curve))
      << "\">\n";
  } else {
    h << "<p>No learning-curve.svg in the folder (gnuplot was missing when it trained).</p>\n";
  }

  h << "<h2>Evaluations</h2>\n";
  std::string rows;
  std::vector<std::string> others;
  std::size_t evaluations = 0;
  for (const fs::path& f : files_ending(dir, {".txt"})) {
    const std::string name = f.filename().string();
    if (name.rfind("evaluation", 0) != 0) continue;
    if (++evaluations > kMaxEvaluations) {
      h << "<p>Also in the folder, not shown: " << esc(name) << "</p>\n";
      continue;
    }
    const std::string row = evaluation_html(f);
    if (!row.empty()) rows += row;
    else others.push_back(name);
  }
  if (!rows.empty())
    h << "<table><tr><th>file</th><th>candidate</th><th>baseline</th><th>matches</th><th>seeds</th><th>W–D–L</th>"
         "<th>mean goal difference</th><th>95 % interval (over seeds)</th></tr>\n"
      << rows << "</table>\n";
  for (const std::string& name : others) {  // a league table, or a report in another form: as it is
    std::string text = read_bundle_file(dir + "/" + name);
    if (text.size() > kMaxShownText) text = text.substr(0, kMaxShownText) + "\n... (cut: the file is longer)";
    h << "<h3>" << esc(name) << "</h3>\n<pre>" << esc(text) << "</pre>\n";
  }
  if (rows.empty() && others.empty()) h << "<p>Not evaluated: no evaluation*.txt in the folder.</p>\n";

  h << "<h2>What it learned: θ's changes from its starting team</h2>\n";
  const json changed = summary.value("changed_parameters", json::object());
  if (changed.is_object() && !changed.empty()) {
    h << "<table><tr><th>parameter</th><th>start</th><th>learned</th><th>change</th></tr>\n";
    for (const auto& [name, v] : changed.items()) {
      if (!v.is_object()) continue;
      const json start = v.value("start", json()), learned = v.contains("best") ? v["best"] : v.value("learned", json());
      const bool numbers = start.is_number() && learned.is_number();
      h << "<tr><td>" << esc(name) << "</td><td class=\"num\">" << (numbers ? number(start.get<double>()) : esc(text_of(start)))
        << "</td><td class=\"num\">" << (numbers ? number(learned.get<double>()) : esc(text_of(learned)))
        << "</td><td class=\"num\">" << (numbers ? number(learned.get<double>() - start.get<double>(), "%+.4g") : "")
        << "</td></tr>\n";
    }
    h << "</table>\n";
  } else {
    h << "<p>No parameter of θ changed.</p>\n";
  }
  // The soccer MDP learns a policy subtree instead (summary.json names it).
  if (summary.contains("tree") && summary["tree"].is_string())
    h << "<p>Its decision tree: <code>" << esc(summary["tree"].get<std::string>()) << "</code>.</p>\n";

  h << "<h2>Replays</h2>\n";
  const std::vector<fs::path> replays = files_ending(dir, {".html", ".jsonl"});
  if (replays.empty()) h << "<p>No replay in the folder (<code>coulomb match --log</code>, then <code>coulomb replay</code>).</p>\n";
  else {
    h << "<ul>\n";
    for (std::size_t i = 0; i < replays.size() && i < kMaxReplays; ++i)
      h << "<li><a href=\"" << esc(link_to(replays[i], page_dir)) << "\">" << esc(replays[i].filename().string())
        << "</a></li>\n";
    if (replays.size() > kMaxReplays) h << "<li>and " << replays.size() - kMaxReplays << " more</li>\n";
    h << "</ul>\n";
  }
  h << "<script>" << kFiguresScript << "</script>\n";
  h << "</body></html>\n";
  return h.str();
}

std::string sweep_report_html(const std::string& dir) {
  const json plan = folder_json(dir + "/sweep.json");
  const json summary = folder_json(dir + "/summary.json");
  std::ostringstream h;
  h << page_head("coulomb sweep: " + text_of(plan.value("experiment", json("?")))) << "<table>\n";
  for (const char* key : {"experiment_file", "budget", "training_seeds", "sets", "matches", "minutes", "seed"})
    if (plan.contains(key)) h << "<tr><th>" << key << "</th><td>" << esc(text_of(plan[key])) << "</td></tr>\n";
  if (summary.contains("learner")) h << "<tr><th>learner</th><td>" << esc(text_of(summary["learner"])) << "</td></tr>\n";
  h << "</table>\n<h2>Held-out results across training seeds</h2>\n";
  const json table = summary.value("table", json::array());
  if (!table.is_array() || table.empty()) {
    h << "<p>No results in summary.json yet.</p>\n";
  } else {
    h << "<table><tr><th>setting</th><th>values</th><th>opponent</th><th>training seeds</th><th>mean goal difference</th>"
         "<th>95 % interval (across seeds)</th><th>seeds ahead</th><th>ahead, own interval above 0</th></tr>\n";
    std::size_t rows = 0;
    for (const json& r : table) {
      if (!r.is_object() || ++rows > kMaxSweepRows) break;
      const json interval = r.value("interval", json());
      const bool has_interval = interval.is_array() && interval.size() == 2;
      h << "<tr><td class=\"num\">" << esc(text_of(r.value("setting", json()))) << "</td><td>" << esc(text_of(r.value("values", json())))
        << "</td><td>" << esc(text_of(r.value("opponent", json()))) << "</td><td class=\"num\">"
        << esc(text_of(r.value("training_seeds", json()))) << "</td><td class=\"num\">"
        << number(number_or_nan(r.value("mean_goal_difference", json())), "%+.3f") << "</td><td class=\"num\">"
        << (has_interval ? "[" + number(number_or_nan(interval[0]), "%+.3f") + ", " + number(number_or_nan(interval[1]), "%+.3f") + "]"
                         : std::string("(one seed)"))
        << "</td><td class=\"num\">" << esc(text_of(r.value("seeds_ahead", json()))) << "</td><td class=\"num\">"
        << esc(text_of(r.value("seeds_significantly_ahead", json()))) << "</td></tr>\n";
    }
    h << "</table>\n";
    if (table.size() > kMaxSweepRows) h << "<p>" << table.size() - kMaxSweepRows << " more rows in sweep.csv.</p>\n";
  }
  h << "<h2>Learning curves: mean and range over training seeds</h2>\n";
  const std::string curves = dir + "/learning-curves.svg";
  if (fs::is_regular_file(fs::symlink_status(curves)))
    h << "<img class=\"figure\" alt=\"learning curves\" src=\"data:image/svg+xml;base64," << base64(read_bundle_file(curves)) << "\">\n";
  else
    h << "<p>No learning-curves.svg in the folder (gnuplot was missing, or the learner writes no curve).</p>\n";
  h << "<p>Each training's own folder (<code>setting-N/seed-K/runs/</code>) has its own report: <code>coulomb report</code> on it.</p>\n";
  h << "<script>" << kFiguresScript << "</script>\n</body></html>\n";
  return h.str();
}

std::string report_command(const ReportOptions& o) {
  if (!fs::is_directory(o.run_dir)) throw ConfigError(o.run_dir, 0, "not a run folder");
  const fs::path page_dir = fs::path(o.html).parent_path().empty() ? fs::path(".") : fs::path(o.html).parent_path();
  // A sweep's folder is told by its plan, sweep.json.
  const bool sweep = fs::is_regular_file(fs::symlink_status(o.run_dir + "/sweep.json"));
  const std::string page = sweep ? sweep_report_html(o.run_dir) : run_report_html(o.run_dir, page_dir.string());
  write_file_atomically(o.html, page);
  return "wrote " + o.html + "\n";
}

}  // namespace coulomb
