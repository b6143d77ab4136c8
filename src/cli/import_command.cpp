#include "cli/import_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/error.hpp"
#include "core/file_io.hpp"
#include "core/text.hpp"
#include "map/npy.hpp"
#include "map/sdf_world.hpp"
#include "scenario/scenario_io.hpp"
#include "scenario/world_import.hpp"

namespace navbed::cli {
namespace {

namespace fs = std::filesystem;

/// "X,Y" or, `with_yaw`, "X,Y,YAW" from option `flag`.
std::vector<double> ParseNumbers(const std::string& text, const std::string& flag, bool with_yaw) {
  std::string spaced = text;
  std::replace(spaced.begin(), spaced.end(), ',', ' ');
  std::vector<double> values;
  bool finite = true;
  for (std::string_view word : SplitWhitespace(spaced)) {
    const std::string w(word);
    char* end = nullptr;
    values.push_back(std::strtod(w.c_str(), &end));
    finite = finite && end != w.c_str() && *end == '\0' && std::isfinite(values.back());
  }
  if (!finite || !(values.size() == 2 || (with_yaw && values.size() == 3))) {
    throw InputError(Problem{
        SourceLocation{"navbed import", 0, 0}, flag, text,
        with_yaw ? "must be X,Y or X,Y,YAW (finite numbers)" : "must be X,Y (finite numbers)"});
  }
  return values;
}

/// --start and --goal are required by the command line.
scenario::ImportSettings SdfSettings(const ImportOptions& o, const std::string& name,
                                     const std::string& source) {
  const std::vector<double> start = ParseNumbers(o.start, "--start", true);
  const std::vector<double> goal = ParseNumbers(o.goal, "--goal", false);
  scenario::ImportSettings s;
  s.name = name;
  s.source = source;
  s.resolution_m = o.resolution_m;
  s.margin_m = o.margin_m;
  s.start = Pose2{Vec2(start[0], start[1]), start.size() == 3 ? start[2] : 0.0};
  s.goal_m = Vec2(goal[0], goal[1]);
  s.goal_tolerance_m = o.tolerance_m;
  return s;
}

}  // namespace

int RunImport(const ImportOptions& o) {
  CheckCanWriteOrThrow(o.out, "--out");
  const std::string name = o.name.empty() ? fs::path(o.world_file).stem().string() : o.name;
  const std::string source = fs::path(o.world_file).filename().string();
  const map::SdfWorld world = map::LoadSdfWorld(o.world_file);
  scenario::ImportSettings settings;
  if (o.kind == "barn") {
    const map::Int64Matrix path = map::LoadNpyInt64Matrix(o.path_file);
    if (path.cols != 2 || path.rows < 1) {
      throw InputError(Problem{SourceLocation{o.path_file, 0, 0}, "shape",
                               std::to_string(path.rows) + " x " + std::to_string(path.cols),
                               "a reference path must be n x 2 cells, n >= 1"});
    }
    settings = scenario::barn::Settings(name, source, o.resolution_m, o.prior,
                                        scenario::barn::ReferenceLengthM(path));
  } else {
    settings = SdfSettings(o, name, source);
  }
  const std::string yaml = scenario::ImportedScenarioYaml(world, settings);
  // Read back as navbed run would: a scenario that does not load is not written.
  const std::string out_path = fs::absolute(o.out).lexically_normal().string();
  try {
    scenario::ParseScenario(yaml, out_path);
  } catch (const InputError& error) {
    std::vector<Problem> problems = error.problems();
    for (Problem& p : problems) p.rule += " (in the scenario it would write; nothing written)";
    throw InputError(problems);
  }
  WriteFileAtomically(o.out, yaml);
  std::fprintf(stderr, "navbed import: %s: %zu cylinders, %zu boxes -> %s\n", o.world_file.c_str(),
               world.cylinders.size(), world.boxes.size(), o.out.c_str());
  return 0;
}

}  // namespace navbed::cli
