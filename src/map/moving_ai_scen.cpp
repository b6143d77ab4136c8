#include "map/moving_ai_scen.hpp"

#include <filesystem>

#include "core/file_io.hpp"
#include "core/text.hpp"

namespace navbed::map {

std::vector<ScenProblem> ParseScen(std::string_view text, const std::string& path) {
  CheckTextOrThrow(text, path);
  const std::vector<std::string_view> lines = SplitLines(text);
  const std::vector<std::string_view> version =
      lines.empty() ? std::vector<std::string_view>{} : SplitWhitespace(lines[0]);
  if (version.size() != 2 || version[0] != "version" ||
      (version[1] != "1" && version[1] != "1.0")) {
    throw InputError(Problem{SourceLocation{path, 1, 1}, "header",
                             lines.empty() ? "empty file" : "'" + QuoteForMessage(lines[0]) + "'",
                             "a Moving AI scenario file must start with 'version 1'"});
  }
  std::vector<ScenProblem> problems;
  ProblemList errors;
  for (std::size_t index = 1; index < lines.size() && errors.size() < 20; ++index) {
    const int line = static_cast<int>(index) + 1;
    const std::vector<std::string_view> fields = SplitWhitespace(lines[index]);
    if (fields.empty()) continue;
    const SourceLocation where{path, line, 1};
    if (fields.size() != 9) {
      errors.Add(where, "line", std::to_string(fields.size()) + " fields",
                 "must have 9 fields: bucket map width height start_x start_y goal_x goal_y "
                 "optimal_length");
      continue;
    }
    ScenProblem problem;
    problem.line = line;
    problem.map_name = std::string(fields[1]);
    static constexpr const char* kIntNames[] = {"bucket", "", "map_width", "map_height",
                                                "start_x", "start_y", "goal_x", "goal_y"};
    int* const targets[] = {&problem.bucket, nullptr, &problem.map_width, &problem.map_height,
                            &problem.start_x, &problem.start_y, &problem.goal_x, &problem.goal_y};
    bool ok = true;
    for (int k = 0; k < 8; ++k) {
      if (targets[k] == nullptr) continue;
      const auto value = ParseInt(fields[k]);
      if (!value || *value < 0 || *value > kMaxGridSide) {
        errors.Add(where, kIntNames[k], "'" + QuoteForMessage(fields[k]) + "'",
                   "must be an integer in 0.." + std::to_string(kMaxGridSide));
        ok = false;
      } else {
        *targets[k] = static_cast<int>(*value);
      }
    }
    const auto length = ParseDouble(fields[8]);
    if (!length || !std::isfinite(*length) || *length < 0.0) {
      errors.Add(where, "optimal_length", "'" + QuoteForMessage(fields[8]) + "'",
                 "must be a finite number >= 0");
      ok = false;
    } else {
      problem.optimal_length = *length;
    }
    if (ok) problems.push_back(std::move(problem));
  }
  errors.ThrowIfAny();
  return problems;
}

std::vector<ScenProblem> LoadScen(const std::string& path) {
  return ParseScen(ReadFileOrThrow(path), path);
}

void CheckScenAgainstMap(const std::vector<ScenProblem>& problems, const OccupancyGrid& grid,
                         const std::string& scen_path) {
  ProblemList errors;
  for (const ScenProblem& problem : problems) {
    if (errors.size() >= 20) break;
    const SourceLocation where{scen_path, problem.line, 1};
    if (problem.map_width != grid.width() || problem.map_height != grid.height()) {
      errors.Add(where, "map size",
                 std::to_string(problem.map_width) + "x" + std::to_string(problem.map_height),
                 "differs from the map's " + std::to_string(grid.width()) + "x" +
                     std::to_string(grid.height()));
      continue;
    }
    const std::pair<const char*, Cell> ends[] = {{"start", problem.start()},
                                                 {"goal", problem.goal()}};
    for (const auto& [name, cell] : ends) {
      const int x = cell.i, y = problem.map_height - 1 - cell.j;
      const std::string shown = "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
      if (!grid.InBounds(cell)) {
        errors.Add(where, name, shown, "is outside the map");
      } else if (grid.IsBlocked(cell)) {
        errors.Add(where, name, shown, "is on a blocked cell");
      }
    }
  }
  errors.ThrowIfAny();
}

std::string ResolveScenMap(const std::string& scen_path, const std::vector<ScenProblem>& problems,
                           const std::string& explicit_map) {
  namespace fs = std::filesystem;
  if (!explicit_map.empty()) return explicit_map;
  std::vector<fs::path> candidates;
  if (!problems.empty()) {
    const fs::path named = problems.front().map_name;
    candidates.push_back(named);
    candidates.push_back(fs::path(scen_path).parent_path() / named);
    candidates.push_back(fs::path(scen_path).parent_path() / named.filename());
  }
  if (scen_path.size() > 5 && scen_path.compare(scen_path.size() - 5, 5, ".scen") == 0) {
    candidates.push_back(scen_path.substr(0, scen_path.size() - 5));
  }
  std::error_code error;
  for (const fs::path& candidate : candidates) {
    if (fs::is_regular_file(candidate, error)) return candidate.string();
  }
  throw InputError(Problem{SourceLocation{scen_path, 0, 0}, "map", "",
                           "cannot find the map it names; pass --map FILE.map"});
}

}  // namespace navbed::map
