#include "episode/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"
#include "core/file_io.hpp"
#include "episode/batch.hpp"
#include "episode/statistics.hpp"

namespace navbed::episode {
namespace {

using Json = nlohmann::json;

// The value of a record field as text: a top-level key, "variant" (the whole variant), or
// "variant.KEY" (one setting; KEY is itself dotted, like "planner.global").
std::string Field(const Json& record, const std::string& path) {
  const std::string prefix = "variant.";
  const bool setting = path.rfind(prefix, 0) == 0;
  const std::string key = setting ? path.substr(prefix.size()) : path;
  const Json* scope = &record;
  if (setting) scope = record.contains("variant") ? &record["variant"] : nullptr;
  if (!scope || !scope->is_object() || !scope->contains(key)) return "";
  const Json& node = (*scope)[key];
  if (node.is_string()) return node.get<std::string>();
  if (node.is_object() && node.empty()) return "-";
  return node.dump();
}

double Number(const Json& record, const char* key) {
  return record.contains(key) && record[key].is_number() ? record[key].get<double>() : 0.0;
}

bool Success(const Json& r) { return r.value("outcome", "") == "arrived" && Number(r, "collisions") == 0; }

std::string Fixed(double v, int decimals) {
  if (std::isnan(v)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

std::string Rate(const Interval& i) {
  if (std::isnan(i.estimate)) return "-";
  return Fixed(100 * i.estimate, 1) + " % [" + Fixed(100 * i.lo, 1) + ", " + Fixed(100 * i.hi, 1) + "]";
}

/// A record's job: its job_key (navbed batch writes one), else scenario file, variant and seed.
std::string JobKey(const Json& r) {
  if (r.contains("job_key") && r["job_key"].is_string()) return r["job_key"].get<std::string>();
  return r.value("scenario_file", r.value("scenario", "")) + "|" +
         r.value("variant", Json::object()).dump() + "|" + std::to_string(r.value("seed", 0ull));
}

/// Every record of `files`, in order; repeated jobs refused or dropped by `duplicates`.
std::vector<Json> Load(const std::vector<std::string>& files, const std::string& duplicates) {
  std::vector<Json> records;
  std::map<std::string, SourceLocation> first_seen;
  std::size_t repeats = 0;
  SourceLocation first_repeat, its_original;
  for (const std::string& file : files) {
    std::istringstream in(ReadFileOrThrow(file));
    int number = 0;
    for (std::string line; std::getline(in, line);) {
      ++number;
      if (line.empty()) continue;
      Json record = Json::parse(line, nullptr, false);
      if (record.is_discarded() || !record.is_object() || !record.contains("outcome")) {
        throw InputError(Problem{SourceLocation{file, number, 1}, "", "", "not a navbed result record"});
      }
      const auto [seen, fresh] =
          first_seen.emplace(JobKey(record), SourceLocation{file, number, 1});
      if (!fresh) {
        if (repeats++ == 0)
          first_repeat = SourceLocation{file, number, 1}, its_original = seen->second;
        continue;
      }
      records.push_back(std::move(record));
    }
  }
  if (repeats > 0 && duplicates != "first") {
    throw InputError(Problem{first_repeat, "", "",
                             std::to_string(repeats) +
                                 " record(s) repeat a job (scenario, variant, seed) already read, "
                                 "this one first (the job's first record: " +
                                 its_original.ToString() +
                                 "); --duplicates first keeps the first of each"});
  }
  if (repeats > 0)
    std::fprintf(stderr, "report: dropped %zu record(s) repeating a job already read\n", repeats);
  return records;
}

struct Row {
  std::vector<std::string> group;
  Json values = Json::object();
  std::vector<double> times;                                ///< over the successes
  std::map<std::size_t, std::pair<int, int>> by_obstacles;  ///< count -> (successes, episodes)
};

std::string Escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '&') out += "&amp;";
    else out += ch;
  }
  return out;
}

const char* const kPalette[] = {"#1f5fd0", "#e07000", "#109050", "#c02040", "#7040b0", "#808000", "#008080", "#a05030"};

// success.svg: one bar per group with its Wilson interval.
std::string SuccessChart(const std::vector<Row>& rows) {
  const int bar = 28, left = 260, width = 760, height = 60 + bar * static_cast<int>(rows.size()) + 40;
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='10' y='20' font-size='14'>Success (arrived, no collision) with 95% Wilson interval</text>\n";
  const double scale = (width - left - 30) / 100.0;
  for (int t = 0; t <= 100; t += 20) {
    const double x = left + t * scale;
    svg << "<line x1='" << x << "' y1='40' x2='" << x << "' y2='" << height - 30 << "' stroke='#ddd'/>"
        << "<text x='" << x << "' y='" << height - 12 << "' text-anchor='middle'>" << t << "%</text>\n";
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Json& s = rows[k].values["success"];
    const double y = 50 + bar * static_cast<double>(k);
    std::string label;
    for (const std::string& g : rows[k].group) label += (label.empty() ? "" : " / ") + g;
    svg << "<text x='" << left - 8 << "' y='" << y + 15 << "' text-anchor='end'>" << Escape(label) << "</text>"
        << "<rect x='" << left << "' y='" << y + 4 << "' width='" << 100 * s[0].get<double>() * scale << "' height='" << bar - 10
        << "' fill='" << kPalette[k % 8] << "'/>"
        << "<line x1='" << left + 100 * s[1].get<double>() * scale << "' y1='" << y + 9 << "' x2='" << left + 100 * s[2].get<double>() * scale
        << "' y2='" << y + 9 << "' stroke='black' stroke-width='2'/>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

// time.svg: box (quartiles), median and whiskers (min, max) of the time to goal per group.
std::string TimeChart(const std::vector<Row>& rows) {
  double hi = 1.0;
  for (const Row& r : rows) {
    for (double t : r.times) hi = std::max(hi, t);
  }
  const int bar = 28, left = 260, width = 760, height = 60 + bar * static_cast<int>(rows.size()) + 40;
  const double scale = (width - left - 30) / hi;
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='10' y='20' font-size='14'>Time to goal over the successes, s (box: quartiles, line: median, whiskers: range)</text>\n";
  const double step = hi > 100 ? 20 : 10;
  for (double t = 0; t <= hi; t += step) {
    const double x = left + t * scale;
    svg << "<line x1='" << x << "' y1='40' x2='" << x << "' y2='" << height - 30 << "' stroke='#ddd'/>"
        << "<text x='" << x << "' y='" << height - 12 << "' text-anchor='middle'>" << t << "</text>\n";
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    std::vector<double> t = rows[k].times;
    const double y = 50 + bar * static_cast<double>(k);
    std::string label;
    for (const std::string& g : rows[k].group) label += (label.empty() ? "" : " / ") + g;
    svg << "<text x='" << left - 8 << "' y='" << y + 15 << "' text-anchor='end'>" << Escape(label) << "</text>\n";
    if (t.empty()) continue;
    std::sort(t.begin(), t.end());
    const auto q = [&](double p) { return Percentile(t, p); };
    const auto x = [&](double v) { return left + v * scale; };
    svg << "<line x1='" << x(t.front()) << "' y1='" << y + 12 << "' x2='" << x(t.back()) << "' y2='" << y + 12 << "' stroke='black'/>"
        << "<rect x='" << x(q(0.25)) << "' y='" << y + 4 << "' width='" << x(q(0.75)) - x(q(0.25)) << "' height='" << bar - 10
        << "' fill='" << kPalette[k % 8] << "' stroke='black'/>"
        << "<line x1='" << x(q(0.5)) << "' y1='" << y + 4 << "' x2='" << x(q(0.5)) << "' y2='" << y + bar - 6
        << "' stroke='white' stroke-width='2'/>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

// success_by_obstacles.svg: success rate against the number of unknown obstacles, a line per group.
std::string ObstacleChart(const std::vector<Row>& rows) {
  std::size_t most = 1;
  for (const Row& r : rows) {
    if (!r.by_obstacles.empty()) most = std::max(most, r.by_obstacles.rbegin()->first);
  }
  const int left = 60, right = 240, top = 40, width = 760, height = 380;
  const double sx = (width - left - right) / static_cast<double>(most), sy = (height - top - 50) / 100.0;
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='10' y='20' font-size='14'>Success rate against the number of unknown obstacles on the path</text>\n";
  for (int p = 0; p <= 100; p += 20) {
    const double y = height - 50 - p * sy;
    svg << "<line x1='" << left << "' y1='" << y << "' x2='" << width - right << "' y2='" << y << "' stroke='#ddd'/>"
        << "<text x='" << left - 6 << "' y='" << y + 4 << "' text-anchor='end'>" << p << "%</text>\n";
  }
  for (std::size_t c = 0; c <= most; ++c) {
    svg << "<text x='" << left + c * sx << "' y='" << height - 32 << "' text-anchor='middle'>" << c << "</text>\n";
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    std::string points;
    for (const auto& [count, tally] : rows[k].by_obstacles) {
      const double x = left + count * sx, y = height - 50 - 100.0 * tally.first / tally.second * sy;
      points += std::to_string(x) + "," + std::to_string(y) + " ";
      svg << "<circle cx='" << x << "' cy='" << y << "' r='3' fill='" << kPalette[k % 8] << "'/>";
    }
    std::string label;
    for (const std::string& g : rows[k].group) label += (label.empty() ? "" : " / ") + g;
    svg << "<polyline points='" << points << "' fill='none' stroke='" << kPalette[k % 8] << "' stroke-width='2'/>"
        << "<text x='" << width - right + 10 << "' y='" << top + 16 * static_cast<double>(k) + 10 << "' fill='" << kPalette[k % 8]
        << "'>" << Escape(label) << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

/// One row of the table: the statistics of one group's records.
/// The mean of `v` summed in sorted order: the same records in any order (a merged sweep's
/// shards, say) give the same report, to the bit. NaN when empty.
double SortedMean(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

/// The crowd columns of a group whose records have a crowd's fields (tools/crowd/social.py
/// tabulates the other crowd metrics); nothing for a group without.
void AddCrowdColumns(const std::vector<const Json*>& members, Row& row) {
  int with_people = 0, person_at_fault = 0;
  std::vector<double> person_distance;
  for (const Json* r : members) {
    if (!r->contains("person_collisions")) continue;
    ++with_people;
    person_at_fault += Number(*r, "person_collisions_at_fault") > 0;
    person_distance.push_back(Number(*r, "min_person_distance_m"));
  }
  if (with_people == 0) return;
  const Interval person = Wilson(person_at_fault, with_people);
  row.values["person_at_fault"] = {person.estimate, person.lo, person.hi};
  row.values["min_person_distance_m"] = SortedMean(person_distance);
}

Row SummariseGroup(const std::vector<std::string>& group, const std::vector<const Json*>& members) {
  const int n = static_cast<int>(members.size());
  int successes = 0, collisions = 0, at_fault = 0, timeouts = 0, non_stoppable = 0, invalid = 0,
      overruns = 0;
  std::vector<double> times, lengths, efficiencies, clearances, sct, jerk, scores;
  double replans = 0, worst_p99 = 0;
  for (const Json* r : members) {
    const bool ok = Success(*r);
    successes += ok;
    collisions += Number(*r, "collisions") > 0;
    bool fault = false;
    for (const Json& e : r->value("collision_events", Json::array()))
      fault = fault || e.value("robot_at_fault", false);
    at_fault += fault;
    timeouts += r->value("outcome", "") == "timeout";
    non_stoppable += static_cast<int>(Number(*r, "non_stoppable_cycles"));
    invalid += r->value("outcome", "") == "sim_invalid";
    overruns += static_cast<int>(Number(*r, "control_overruns"));
    const double t = Number(*r, "time_s"), t_star = Number(*r, "t_star_s");
    if (ok) {
      times.push_back(t);
      lengths.push_back(Number(*r, "path_length_m"));
      efficiencies.push_back(Number(*r, "path_efficiency"));
    }
    sct.push_back(ok && t_star > 0 ? t_star / std::max(t, t_star) : 0.0);
    clearances.push_back(Number(*r, "min_clearance_m"));
    jerk.push_back(Number(*r, "linear_jerk_sq_integral"));
    replans += Number(*r, "replans");
    if (r->contains("barn_score")) scores.push_back(Number(*r, "barn_score"));
    worst_p99 = std::max(worst_p99, Number(*r, "control_ms_p99"));
  }
  std::sort(clearances.begin(), clearances.end());
  const Interval success = Wilson(successes, n), collision = Wilson(collisions, n),
                 timeout = Wilson(timeouts, n);
  const Interval fault = Wilson(at_fault, n);
  const Interval time = BootstrapMean(times);
  Row row;
  row.group = group;
  row.values["episodes"] = n;
  row.values["success"] = {success.estimate, success.lo, success.hi};
  row.values["collision"] = {collision.estimate, collision.lo, collision.hi};
  row.values["timeout"] = {timeout.estimate, timeout.lo, timeout.hi};
  row.values["collision_at_fault"] = {fault.estimate, fault.lo, fault.hi};
  row.times = times;
  for (const Json* r : members) {
    const std::size_t obstacles = r->value("unknown_cells", Json::array()).size();
    auto& [k, total] = row.by_obstacles[obstacles];
    k += Success(*r);
    ++total;
  }
  row.values["time_s"] = {time.estimate, time.lo, time.hi};
  row.values["sct"] = SortedMean(sct);
  row.values["path_length_m"] = SortedMean(lengths);
  row.values["path_efficiency"] = SortedMean(efficiencies);
  row.values["min_clearance_p5_m"] =
      clearances.empty() ? std::nan("") : Percentile(clearances, 0.05);
  row.values["linear_jerk_sq_integral"] = SortedMean(jerk);
  row.values["control_ms_p99_worst"] = worst_p99;
  row.values["replans_mean"] = n ? replans / n : 0.0;
  row.values["non_stoppable_cycles"] = non_stoppable;
  row.values["sim_invalid"] = invalid;
  row.values["control_overruns"] = overruns;
  if (!scores.empty()) {
    const Interval score = BootstrapMean(scores);
    row.values["barn_score"] = {score.estimate, score.lo, score.hi};
  }
  AddCrowdColumns(members, row);
  return row;
}

/// The paired comparison `pair` ("KEY=A,B") over `records`, matched on scenario file, seed and
/// every other variant setting.
Json PairedComparison(const std::vector<Json>& records, const std::string& pair) {
  const std::size_t eq = pair.find('='), comma = pair.find(',');
  if (eq == std::string::npos || comma == std::string::npos || comma < eq) {
    throw InputError(Problem{SourceLocation{"--pair", 0, 0}, "", pair, "must be KEY=A,B"});
  }
  const std::string key = pair.substr(0, eq), a = pair.substr(eq + 1, comma - eq - 1),
                    b = pair.substr(comma + 1);
  // Match on scenario file, seed and every other variant setting.
  const auto match_key = [&](const Json& r) {
    Json variant = r.value("variant", Json::object());
    variant.erase(key);
    return r.value("scenario_file", r.value("scenario", "")) + "|" + variant.dump() + "|" +
           std::to_string(r.value("seed", 0ull));
  };
  std::map<std::string, const Json*> first, second;
  for (const Json& r : records) {
    const std::string value = Field(r, "variant." + key);
    if (value == a) first[match_key(r)] = &r;
    if (value == b) second[match_key(r)] = &r;
  }
  int both = 0, only_a = 0, only_b = 0, neither = 0;
  std::vector<double> differences;
  for (const auto& [k, ra] : first) {
    const auto it = second.find(k);
    if (it == second.end()) continue;
    const bool sa = Success(*ra), sb = Success(*it->second);
    both += sa && sb, only_a += sa && !sb, only_b += !sa && sb, neither += !sa && !sb;
    if (sa && sb) differences.push_back(Number(*it->second, "time_s") - Number(*ra, "time_s"));
  }
  const Interval diff = BootstrapMean(differences);
  return {{"key", key},
          {"a", a},
          {"b", b},
          {"pairs", both + only_a + only_b + neither},
          {"both", both},
          {"only_a", only_a},
          {"only_b", only_b},
          {"neither", neither},
          {"mcnemar_p", McNemarExactP(only_a, only_b)},
          {"time_difference_s", {diff.estimate, diff.lo, diff.hi}}};
}

void WritePlots(const std::string& plots_dir, const std::vector<Row>& rows) {
  std::error_code error;
  std::filesystem::create_directories(plots_dir, error);
  if (!std::filesystem::is_directory(plots_dir)) {
    throw InputError(
        Problem{SourceLocation{"--plots", 0, 0}, "", plots_dir, "cannot make this folder"});
  }
  const std::string dir = plots_dir + "/";
  WriteFileAtomically(dir + "success.svg", SuccessChart(rows));
  WriteFileAtomically(dir + "time.svg", TimeChart(rows));
  WriteFileAtomically(dir + "success_by_obstacles.svg", ObstacleChart(rows));
}

/// The table's headers, and one row's cells under them.
const std::vector<std::string>& TableHeaders() {
  static const std::vector<std::string> headers{"episodes",
                                                "success (95% CI)",
                                                "collision",
                                                "at fault",
                                                "timeout",
                                                "time to goal s (95% CI)",
                                                "SCT",
                                                "path m",
                                                "efficiency",
                                                "min clearance p5 m",
                                                "jerk",
                                                "cycle p99 ms",
                                                "replans",
                                                "non-stoppable",
                                                "sim invalid",
                                                "overruns",
                                                "BARN score (95% CI)",
                                                "person hit at fault",
                                                "min person distance m"};
  return headers;
}

std::vector<std::string> TableCells(const Json& v) {
  const auto triple = [](const Json& t) {
    return Interval{t[0].get<double>(), t[1].get<double>(), t[2].get<double>()};
  };
  const Interval time = triple(v["time_s"]);
  const auto number = [](const Json& x) { return x.is_number() ? x.get<double>() : std::nan(""); };
  return std::vector<std::string>{
      std::to_string(v["episodes"].get<int>()),
      Rate(triple(v["success"])),
      Rate(triple(v["collision"])),
      Rate(triple(v["collision_at_fault"])),
      Rate(triple(v["timeout"])),
      std::isnan(time.estimate)
          ? "-"
          : Fixed(time.estimate, 1) + " [" + Fixed(time.lo, 1) + ", " + Fixed(time.hi, 1) + "]",
      Fixed(number(v["sct"]), 3),
      Fixed(number(v["path_length_m"]), 1),
      Fixed(number(v["path_efficiency"]), 3),
      Fixed(number(v["min_clearance_p5_m"]), 3),
      Fixed(number(v["linear_jerk_sq_integral"]), 1),
      Fixed(number(v["control_ms_p99_worst"]), 3),
      Fixed(number(v["replans_mean"]), 1),
      std::to_string(v["non_stoppable_cycles"].get<int>()),
      std::to_string(v["sim_invalid"].get<int>()),
      std::to_string(v["control_overruns"].get<int>()),
      v.contains("barn_score") ? Fixed(v["barn_score"][0].get<double>(), 3) + " [" +
                                     Fixed(v["barn_score"][1].get<double>(), 3) + ", " +
                                     Fixed(v["barn_score"][2].get<double>(), 3) + "]"
                               : "-",
      v.contains("person_at_fault") ? Rate(triple(v["person_at_fault"])) : "-",
      v.contains("min_person_distance_m") ? Fixed(number(v["min_person_distance_m"]), 3) : "-"};
}

/// The paired comparison as one sentence (the Markdown report's last line).
std::string PairedSentence(const Json& paired) {
  std::ostringstream out;
  out << "Paired on scenario and seed, " << paired["key"].get<std::string>() << " = "
      << paired["a"].get<std::string>() << " (A) against " << paired["b"].get<std::string>()
      << " (B): " << paired["pairs"].get<int>() << " pairs, both arrived "
      << paired["both"].get<int>() << ", only A " << paired["only_a"].get<int>() << ", only B "
      << paired["only_b"].get<int>() << ", neither " << paired["neither"].get<int>()
      << "; McNemar exact p = " << Fixed(paired["mcnemar_p"].get<double>(), 4)
      << "; time B - A over pairs both arrived: "
      << Fixed(paired["time_difference_s"][0].get<double>(), 2) << " s ["
      << Fixed(paired["time_difference_s"][1].get<double>(), 2) << ", "
      << Fixed(paired["time_difference_s"][2].get<double>(), 2) << "]";
  return out.str();
}

constexpr const char* kHtmlStyle =
    "body{font:14px sans-serif;margin:16px;color:#222}table{border-collapse:collapse;margin:8px 0}"
    "td,th{border:1px solid #ccc;padding:3px "
    "6px;text-align:right}th{background:#f3f3f3;cursor:pointer}"
    "td:first-child,th:first-child{text-align:left}.charts svg{margin-right:12px}"
    ".video{display:inline-block;margin:6px;vertical-align:top}.video "
    "p{font-family:monospace;margin:2px}";

/// The sortable episode table's script: a click on a header sorts by that column (numbers as
/// numbers); any script error lands in body's data-errors for the browser test.
constexpr const char* kHtmlScript = R"JS(
window.onerror = function(message) { document.body.dataset.errors += message + ";"; };
const consoleError = console.error;
console.error = (...args) => { document.body.dataset.errors += args.join(" ") + ";"; consoleError(...args); };
// Each embedded video counts itself once its metadata loaded, or as an error.
document.body.dataset.videosLoaded = "0"; document.body.dataset.videoErrors = "0";
for (const video of document.querySelectorAll("video")) {
  const count = key => () => { document.body.dataset[key] = String(Number(document.body.dataset[key]) + 1); };
  video.addEventListener("loadedmetadata", count("videosLoaded"));
  video.addEventListener("error", count("videoErrors"));
  if (video.readyState >= 1) count("videosLoaded")();
}
for (const table of document.querySelectorAll("table.sortable")) {
  table.querySelectorAll("th").forEach((th, column) => th.onclick = () => {
    const body = table.tBodies[0], rows = Array.from(body.rows);
    const up = th.dataset.order !== "up"; th.dataset.order = up ? "up" : "down";
    const value = r => { const t = r.cells[column].textContent; const n = parseFloat(t); return isNaN(n) ? t : n; };
    rows.sort((a, b) => { const x = value(a), y = value(b); return (x < y ? -1 : x > y ? 1 : 0) * (up ? 1 : -1); });
    rows.forEach(r => body.appendChild(r));
  });
}
document.body.dataset.ready = "1";
)JS";

/// One row per record: the episode table of the HTML report, each linking to its record.
std::string EpisodeTable(const std::vector<Json>& records) {
  std::ostringstream out;
  out << "<table class='sortable' "
         "id='episodes'><thead><tr><th>job</th><th>scenario</th><th>variant</th><th>seed</th>"
         "<th>outcome</th><th>time s</th><th>path m</th><th>min clearance "
         "m</th><th>replans</th><th>recoveries</th>"
         "<th>record</th></tr></thead><tbody>\n";
  for (std::size_t k = 0; k < records.size(); ++k) {
    const Json& r = records[k];
    const auto number = [&](const char* key, int digits) { return Fixed(Number(r, key), digits); };
    out << "<tr><td>" << k << "</td><td>" << Escape(r.value("scenario", "")) << "</td><td>"
        << Escape(r.value("variant", Json::object()).dump()) << "</td><td>" << r.value("seed", 0ull)
        << "</td><td>" << Escape(r.value("outcome", "")) << "</td><td>" << number("time_s", 1)
        << "</td><td>" << number("path_length_m", 2) << "</td><td>" << number("min_clearance_m", 3)
        << "</td><td>" << number("replans", 0) << "</td><td>" << number("recoveries", 0)
        << "</td><td><a href='records/job-" << k << ".json'>json</a></td></tr>\n";
  }
  out << "</tbody></table>\n";
  return out.str();
}

/// The failure videos of `records` found in `videos_dir`, copied beside the page and embedded
/// with each episode's key facts.
std::string FailureVideos(const std::vector<Json>& records, const std::string& videos_dir,
                          const std::string& dir) {
  namespace fs = std::filesystem;
  std::ostringstream out;
  int embedded = 0;
  for (const Json& r : records) {
    if (Success(r) || videos_dir.empty()) continue;
    const std::string name = FailureVideoNameOfJob(r.value("job_key", ""));
    const fs::path video = fs::path(videos_dir) / (name + ".mp4");
    if (name.empty() || !fs::is_regular_file(video)) continue;
    std::error_code error;
    fs::copy_file(video, fs::path(dir) / "videos" / (name + ".mp4"),
                  fs::copy_options::overwrite_existing, error);
    if (error)
      throw InputError(
          Problem{SourceLocation{video.string(), 0, 0}, "", "", "cannot copy: " + error.message()});
    out << "<div class='video'><video controls preload='metadata' width='480' src='videos/" << name
        << ".mp4'></video><p>" << Escape(r.value("scenario", "")) << " seed "
        << r.value("seed", 0ull) << ": " << Escape(r.value("outcome", "")) << " after "
        << Fixed(Number(r, "time_s"), 1) << " s</p><p>"
        << Escape(r.value("variant", Json::object()).dump()) << ", " << Number(r, "collisions")
        << " collisions, " << Number(r, "replans") << " replans, " << Number(r, "recoveries")
        << " recoveries</p></div>\n";
    ++embedded;
  }
  if (embedded == 0)
    return "<p>No failure videos" +
           std::string(videos_dir.empty() ? " (no --videos folder given)" : "") + ".</p>\n";
  return out.str();
}

/// DIR/index.html: the groups' table with intervals, the paired comparison, the charts (the
/// same SVGs as --plots, inline: they need no library, no network and print as they are), every
/// episode in a sortable table linking to its record (DIR/records/job-N.json), and the failure
/// videos embedded with their key facts.
void WriteHtmlReport(const ReportOptions& options, const std::vector<Row>& rows,
                     const std::vector<std::string>& keys, const Json& paired,
                     const std::vector<Json>& records) {
  namespace fs = std::filesystem;
  const std::string& dir = options.html_dir;
  std::error_code error;
  fs::create_directories(fs::path(dir) / "records", error);
  fs::create_directories(fs::path(dir) / "videos", error);
  if (!fs::is_directory(fs::path(dir) / "records")) {
    throw InputError(Problem{SourceLocation{"--html", 0, 0}, "", dir, "cannot make this folder"});
  }
  for (std::size_t k = 0; k < records.size(); ++k) {
    WriteFileAtomically(dir + "/records/job-" + std::to_string(k) + ".json",
                        records[k].dump(2) + "\n");
  }
  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><title>navbed "
          "report</title><style>"
       << kHtmlStyle << "</style></head>\n<body data-errors='' data-episodes='" << records.size()
       << "'>\n"
       << "<h1>navbed report</h1>\n<p>" << records.size() << " episodes in " << rows.size()
       << " groups, from";
  for (const std::string& file : options.files)
    page << " " << Escape(fs::path(file).filename().string());
  page << ".</p>\n<h2>Groups</h2>\n<table id='groups'><thead><tr>";
  for (const std::string& k : keys) page << "<th>" << Escape(k) << "</th>";
  for (const std::string& h : TableHeaders()) page << "<th>" << Escape(h) << "</th>";
  page << "</tr></thead><tbody>\n";
  for (const Row& row : rows) {
    page << "<tr>";
    for (const std::string& g : row.group) page << "<td>" << Escape(g) << "</td>";
    for (const std::string& c : TableCells(row.values)) page << "<td>" << Escape(c) << "</td>";
    page << "</tr>\n";
  }
  page << "</tbody></table>\n";
  if (!paired.is_null()) page << "<p id='paired'>" << Escape(PairedSentence(paired)) << "</p>\n";
  page << "<h2>Charts</h2>\n<div class='charts'>" << SuccessChart(rows) << TimeChart(rows)
       << ObstacleChart(rows) << "</div>\n<h2>Failure videos</h2>\n"
       << FailureVideos(records, options.videos_dir, dir) << "<h2>Episodes</h2>\n"
       << EpisodeTable(records) << "<script>" << kHtmlScript << "</script>\n</body></html>\n";
  WriteFileAtomically(dir + "/index.html", page.str());
}

std::string FormatJson(const std::vector<Row>& rows, const std::vector<std::string>& keys,
                       const Json& paired) {
  std::ostringstream out;
  Json all = Json::array();
  for (const Row& row : rows) {
    Json object = row.values;
    for (std::size_t k = 0; k < keys.size(); ++k) object[keys[k]] = row.group[k];
    all.push_back(object);
  }
  Json doc = {{"groups", all}};
  if (!paired.is_null()) doc["paired"] = paired;
  out << doc.dump(2) << "\n";
  return out.str();
}

std::string FormatCsv(const std::vector<Row>& rows, const std::vector<std::string>& keys) {
  const std::vector<std::string>& headers = TableHeaders();
  std::ostringstream out;
  for (const std::string& k : keys) out << k << ",";
  for (std::size_t k = 0; k < headers.size(); ++k)
    out << '"' << headers[k] << '"' << (k + 1 < headers.size() ? "," : "\n");
  for (const Row& row : rows) {
    for (const std::string& g : row.group) out << '"' << g << "\",";
    const auto c = TableCells(row.values);
    for (std::size_t k = 0; k < c.size(); ++k)
      out << '"' << c[k] << '"' << (k + 1 < c.size() ? "," : "\n");
  }
  return out.str();
}

std::string FormatMarkdown(const std::vector<Row>& rows, const std::vector<std::string>& keys,
                           const Json& paired) {
  const std::vector<std::string>& headers = TableHeaders();
  std::ostringstream out;
  out << "|";
  for (const std::string& k : keys) out << " " << k << " |";
  for (const std::string& h : headers) out << " " << h << " |";
  out << "\n|";
  for (std::size_t k = 0; k < keys.size() + headers.size(); ++k) out << "---|";
  out << "\n";
  for (const Row& row : rows) {
    out << "|";
    for (const std::string& g : row.group) out << " " << g << " |";
    for (const std::string& c : TableCells(row.values)) out << " " << c << " |";
    out << "\n";
  }
  if (!paired.is_null()) out << "\n" << PairedSentence(paired) << "\n";
  return out.str();
}

}  // namespace

std::string Report(const ReportOptions& options) {
  if (options.format != "md" && options.format != "csv" && options.format != "json") {
    throw InputError(
        Problem{SourceLocation{"--format", 0, 0}, "", options.format, "must be md, csv or json"});
  }
  if (options.duplicates != "error" && options.duplicates != "first") {
    throw InputError(Problem{SourceLocation{"--duplicates", 0, 0}, "", options.duplicates,
                             "must be error or first"});
  }
  const std::vector<Json> records = Load(options.files, options.duplicates);
  const std::vector<std::string> keys =
      options.group_by.empty() ? std::vector<std::string>{"scenario", "variant"} : options.group_by;
  std::map<std::vector<std::string>, std::vector<const Json*>> groups;
  for (const Json& r : records) {
    std::vector<std::string> group;
    for (const std::string& key : keys) group.push_back(Field(r, key));
    groups[group].push_back(&r);
  }
  std::vector<Row> rows;
  for (const auto& [group, members] : groups) rows.push_back(SummariseGroup(group, members));
  const Json paired =
      options.pair.empty() ? Json(nullptr) : PairedComparison(records, options.pair);
  if (!options.plots_dir.empty()) WritePlots(options.plots_dir, rows);
  if (!options.html_dir.empty()) WriteHtmlReport(options, rows, keys, paired, records);
  if (options.format == "json") return FormatJson(rows, keys, paired);
  if (options.format == "csv") return FormatCsv(rows, keys);
  return FormatMarkdown(rows, keys, paired);
}

}  // namespace navbed::episode
