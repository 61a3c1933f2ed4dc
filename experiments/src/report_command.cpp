#include "report_command.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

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

std::string base64(const std::string& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned b0 = static_cast<unsigned char>(bytes[i]);
    const unsigned b1 = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0;
    const unsigned b2 = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0;
    const unsigned n = (b0 << 16) | (b1 << 8) | b2;
    out += kDigits[(n >> 18) & 63];
    out += kDigits[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
  }
  return out;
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

// One evaluation report (coulomb evaluate's text) as a table row, or as preformatted text
// when it is a league or not in the form evaluate writes.
std::string evaluation_html(const fs::path& file) {
  const std::string text = read_bundle_file(file.string());
  static const std::regex kPaired(
      R"(^(.*) \(candidate\) vs (.*) \(baseline\): (\d+) matches of ([0-9.]+) min, seeds ([0-9.]+), sides swapped\nwins (\d+)  draws (\d+)  losses (\d+)\nmean goal difference ([-+][0-9.]+)  95% bootstrap interval \[([-+][0-9.]+), ([-+][0-9.]+)\])");
  std::smatch m;
  std::ostringstream out;
  const std::string name = esc(file.filename().string());
  if (std::regex_search(text, m, kPaired)) {
    out << "<tr><td>" << name << "</td><td>" << esc(m[1]) << "</td><td>" << esc(m[2]) << "</td><td>" << esc(m[3])
        << " × " << esc(m[4]) << " min</td><td>" << esc(m[5]) << "</td><td>" << esc(m[6]) << "–" << esc(m[7]) << "–"
        << esc(m[8]) << "</td><td class=\"num\">" << esc(m[9]) << "</td><td>[" << esc(m[10]) << ", " << esc(m[11])
        << "]</td></tr>\n";
    return out.str();
  }
  return "";
}

}  // namespace

std::string run_report_html(const std::string& dir) {
  const std::string summary_path = dir + "/summary.json";
  const json summary = json::parse(read_bundle_file(summary_path), nullptr, false);
  if (summary.is_discarded() || !summary.is_object()) throw ConfigError(summary_path, 0, "not a run's summary (JSON object)");

  std::ostringstream h;
  const std::string title = "coulomb run: " + text_of(summary.value("experiment", json("?")));
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
    << "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; style-src 'unsafe-inline'; "
       "script-src 'unsafe-inline'\">\n"
    << "<title>" << esc(title) << "</title>\n<style>\n"
    << "body{font-family:sans-serif;margin:2em;max-width:70em}table{border-collapse:collapse;margin:.5em 0}"
       "td,th{border:1px solid #bbb;padding:.2em .6em;text-align:left}td.num{text-align:right}"
       "pre{background:#f4f4f4;padding:.6em;overflow:auto}img.figure{max-width:100%;border:1px solid #ddd}\n"
    << "</style></head>\n<body data-errors=\"\">\n"
    << "<script>window.onerror=function(m){document.body.dataset.errors+=m+';'};</script>\n"
    << "<h1>" << esc(title) << "</h1>\n<table>\n";
  for (const char* key : {"experiment_file", "learner", "budget", "evaluations", "learner_seed", "training_seeds",
                          "matches_per_evaluation", "minutes_per_match", "start_team", "opponents", "best_mean_goal_difference",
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
  for (const fs::path& f : files_ending(dir, {".txt"})) {
    const std::string name = f.filename().string();
    if (name.rfind("evaluation", 0) != 0) continue;
    const std::string row = evaluation_html(f);
    if (!row.empty()) rows += row;
    else others.push_back(name);
  }
  if (!rows.empty())
    h << "<table><tr><th>file</th><th>candidate</th><th>baseline</th><th>matches</th><th>seeds</th><th>W–D–L</th>"
         "<th>mean goal difference</th><th>95 % interval (over seeds)</th></tr>\n"
      << rows << "</table>\n";
  for (const std::string& name : others)  // a league table, or a report in another form: as it is
    h << "<h3>" << esc(name) << "</h3>\n<pre>" << esc(read_bundle_file(dir + "/" + name)) << "</pre>\n";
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
    for (const fs::path& f : replays) {
      const std::string name = f.filename().string();
      // A relative link beside the page's folder; the name is percent-encoded where it must be.
      std::string href;
      for (unsigned char c : name) {
        if (std::isalnum(c) || c == '.' || c == '-' || c == '_') href += static_cast<char>(c);
        else {
          char buf[4];
          std::snprintf(buf, sizeof buf, "%%%02X", c);
          href += buf;
        }
      }
      h << "<li><a href=\"" << esc(href) << "\">" << esc(name) << "</a></li>\n";
    }
    h << "</ul>\n";
  }
  h << "<script>window.addEventListener('load',function(){var s=document.querySelectorAll('img.figure'),n=0;"
       "s.forEach(function(i){if(i.complete&&i.naturalWidth>0)n++;});"
       "document.body.dataset.figures=n+' of '+s.length;});</script>\n";
  h << "</body></html>\n";
  return h.str();
}

std::string report_command(const ReportOptions& o) {
  if (!fs::is_directory(o.run_dir)) throw ConfigError(o.run_dir, 0, "not a run folder");
  const std::string page = run_report_html(o.run_dir);
  write_file_atomically(o.html, page);
  return "wrote " + o.html + "\n";
}

}  // namespace coulomb
