// The navbed program: argument parsing for every subcommand (CLI11 is included in this file
// only, since it costs seconds per translation unit), then a call into the subcommand's file.
// Exit codes (DESIGN.md): 0 success, 1 a run whose outcome failed --require-arrival, 2 bad
// input or usage, 3 an internal error (a bug: please report it with the command line).

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "cli/batch_command.hpp"
#include "cli/import_command.hpp"
#include "cli/plan_command.hpp"
#include "cli/run_command.hpp"
#include "cli/scen_command.hpp"
#include "cli/validate_command.hpp"
#include "core/check.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"  // Eigen, for its version macros
#include "planning/planners.hpp"
#include "sim/bullet_info.hpp"

namespace {

constexpr int kExitUsage = 2;
constexpr int kExitInternal = 3;

/// "a | b | c", for an option's help.
std::string JoinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : " | ") + name;
  return text;
}

std::string VersionText() {
  return std::string("navbed ") + NAVBED_VERSION + " (" + navbed::sim::BulletVersionString() +
         ", Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
         std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION) + ")";
}

/// The planner table's names, and with "all" (navbed plan).
std::vector<std::string> PlannerChoices(bool with_all) {
  std::vector<std::string> names = navbed::planning::GlobalPlannerNames();
  if (with_all) names.push_back("all");
  return names;
}

// Each Add*Command declares one subcommand's options; parsing it runs the subcommand, whose exit
// code lands in *exit_code.

void AddValidateCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<navbed::cli::ValidateOptions>();
  CLI::App* command = app.add_subcommand(
      "validate", "Check scenario, map and .scen files; print OK or every problem");
  command->add_option("files", options->files, "Scenario .yaml, ROS map .yaml, .map or .scen")
      ->required();
  command->add_option("--set", options->overrides,
                      "Override a scenario key, e.g. --set robot.radius_m=0.3");
  command->callback([options, exit_code] { *exit_code = navbed::cli::RunValidate(*options); });
}

void AddScenCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<navbed::cli::ScenOptions>();
  CLI::App* command =
      app.add_subcommand("scen", "Run every line of a Moving AI .scen file through a planner");
  command->add_option("file", options->scen_file, "Moving AI scenario file (.scen)")->required();
  command->add_option("--map", options->map_file,
                      "The .map (default: the path the lines name, else FILE without .scen)");
  const std::vector<std::string> planners = PlannerChoices(false);
  command->add_option("--planner", options->planner, JoinNames(planners))
      ->check(CLI::IsMember(planners))
      ->capture_default_str();
  command->add_option("--format", options->format, "jsonl (one object per line) or summary")
      ->check(CLI::IsMember({"jsonl", "summary"}))
      ->capture_default_str();
  command->add_flag("--smooth", options->smooth, "Also smooth each path (adds smoothed_length)");
  command
      ->add_option("--clearance", options->clearance_m,
                   "Smoothing safety distance in cells (Moving AI cells are 1 m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->callback([options, exit_code] { *exit_code = navbed::cli::RunScen(*options); });
}

void AddPlanCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<navbed::cli::PlanOptions>();
  const std::vector<std::string> planners_or_all = PlannerChoices(true);
  CLI::App* command = app.add_subcommand(
      "plan", "Plan on a scenario's known map (or a map with --from/--to) and compare planners");
  command->add_option("file", options->file, "Scenario .yaml, or a .map / ROS .yaml map")
      ->required();
  command->add_option("--from", options->from, "Start cell X,Y in the map file's indexing");
  command->add_option("--to", options->to, "Goal cell X,Y in the map file's indexing");
  command->add_option("--planner", options->planner, JoinNames(planners_or_all))
      ->check(CLI::IsMember(planners_or_all))
      ->capture_default_str();
  command->add_option("--format", options->format, "table (the paper's Table 1) or json")
      ->check(CLI::IsMember({"table", "json"}))
      ->capture_default_str();
  command->add_option("--set", options->overrides, "Override a scenario key");
  command
      ->add_option("--connectivity", options->connectivity,
                   "8 (default, Moving AI rules) or 4 (dijkstra, bfs, astar only)")
      ->check(CLI::IsMember({4, 8}));
  command->add_option("--svg", options->svg, "Write a figure like the paper's Figure 4 (SVG)");
  command
      ->add_option("--clearance", options->clearance_m,
                   "Smoothing safety distance, m (default: robot radius + 0.1, or 0 on a map)")
      ->check(CLI::NonNegativeNumber);
  command->callback([options, exit_code] { *exit_code = navbed::cli::RunPlan(*options); });
}

void AddRunCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<navbed::cli::RunOptions>();
  auto seed = std::make_shared<std::uint64_t>(0);
  auto snapshot_at_s = std::make_shared<double>(0.0);
  CLI::App* command = app.add_subcommand("run", "Run one episode headless");
  command->add_option("scenario", options->scenario, "Scenario .yaml")->required();
  CLI::Option* seed_option =
      command->add_option("--seed", *seed, "Episode seed (default: the scenario's)");
  command->add_option("--json", options->json_file, "Write the result as JSON");
  command->add_option("--trace", options->trace_file, "Write one CSV row per control cycle");
  command->add_option("--set", options->overrides, "Override a scenario key");
  command->add_flag("--require-arrival", options->require_arrival,
                    "Exit 1 unless the robot arrived");
  command->add_option("--video", options->video_file,
                      "Write an H.264 MP4 of the episode (needs ffmpeg)");
  command->add_option("--view", options->view, "top (orthographic, the paper's style) or chase");
  command->add_option("--size", options->size, "Frame size WxH, even numbers (default 1280x720)");
  command->add_option("--fps", options->fps, "Video frames per second (default 30)");
  command->add_option("--speed", options->speed,
                      "Seconds of sim time per second of video (default 1)");
  command->add_option("--snapshot", options->snapshot_file, "Write the final frame as PNG");
  CLI::Option* snapshot_at = command->add_option("--snapshot-at", *snapshot_at_s,
                                                 "Take the snapshot at this sim time instead, s");
  command->add_option("--replay", options->replay_file,
                      "Also write the episode as one self-contained HTML page with a time slider");
  command->add_option(
      "--figure", options->figure_file,
      "Write the paper's Figure 5: four panels (before, bypassing, after, arrived)");
  command->callback([options, seed, snapshot_at_s, seed_option, snapshot_at, exit_code] {
    if (seed_option->count() > 0) options->seed = *seed;
    if (snapshot_at->count() > 0) options->snapshot_at_s = *snapshot_at_s;
    *exit_code = navbed::cli::RunRun(*options);
  });
}

void AddRenderCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<navbed::cli::RenderOptions>();
  auto seed = std::make_shared<std::uint64_t>(0);
  CLI::App* command =
      app.add_subcommand("render", "Draw a scenario's initial state with its global plan");
  command->add_option("scenario", options->scenario, "Scenario .yaml")->required();
  command->add_option("--png", options->png_file, "The PNG to write")->required();
  CLI::Option* seed_option = command->add_option("--seed", *seed, "Episode seed");
  command->add_option("--view", options->view, "top or chase");
  command->add_option("--size", options->size, "Image size WxH (default 1280x720)");
  command->add_option("--set", options->overrides, "Override a scenario key");
  command->callback([options, seed, seed_option, exit_code] {
    if (seed_option->count() > 0) options->seed = *seed;
    *exit_code = navbed::cli::RunRender(*options);
  });
}

void AddBatchCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<navbed::cli::BatchCliOptions>();
  CLI::App* command = app.add_subcommand(
      "batch", "Run scenarios x seeds x variants on a worker pool into JSON Lines");
  command->add_option("scenarios", options->scenarios, "Scenario .yaml files")->required();
  command->add_option("--seeds", options->seeds, "Seed range A-B (default 1-10)");
  command->add_option("--jobs", options->jobs, "Worker threads (default: the number of cores)");
  command->add_option("--vary", options->vary,
                      "key=v1,v2,...: run every value (cross product over --vary)");
  command->add_option("--variant", options->variants,
                      "'k1=v1;k2=v2': a named combination of settings; repeatable");
  command->add_option("--set", options->overrides, "Override a scenario key in every job");
  command->add_option("--shard", options->shard, "K/N: run every N-th job starting at K");
  command->add_option("--out", options->out, "The JSON Lines file (appended; resumable)")
      ->required();
  command->add_option("--videos-of", options->videos_of,
                      "failures: render every episode that did not arrive");
  command->add_option("--video-dir", options->video_dir, "Where --videos-of writes its MP4s");
  command->callback([options, exit_code] { *exit_code = navbed::cli::RunBatchCommand(*options); });
}

void AddImportCommand(CLI::App& app, int* exit_code) {
  CLI::App* command = app.add_subcommand("import", "A scenario from a Gazebo world (SDF)");
  command->require_subcommand(1);
  for (const std::string kind : {"sdf", "barn"}) {
    auto options = std::make_shared<navbed::cli::ImportOptions>();
    options->kind = kind;
    CLI::App* sub = command->add_subcommand(
        kind, kind == "sdf" ? "Static cylinders and boxes of a world as map.shapes"
                            : "A BARN Challenge world with the challenge's rules and score");
    sub->add_option("world", options->world_file, "The .world (SDF) file")->required();
    sub->add_option("--out", options->out, "The scenario .yaml to write")->required();
    sub->add_option("--resolution", options->resolution_m, "Map cell size, m (default 0.05)")
        ->check(CLI::PositiveNumber);
    sub->add_option("--name", options->name, "Scenario name (default: the world file's stem)");
    if (kind == "sdf") {
      sub->add_option("--start", options->start, "X,Y[,YAW]: the robot's start")->required();
      sub->add_option("--goal", options->goal, "X,Y: the goal")->required();
      sub->add_option("--tolerance", options->tolerance_m, "Goal tolerance, m (default 0.3)")
          ->check(CLI::PositiveNumber);
      sub->add_option("--margin", options->margin_m, "Free space around everything, m (default 1)")
          ->check(CLI::NonNegativeNumber);
    } else {
      sub->add_option("--path", options->path_file, "The world's reference path, path_N.npy")
          ->required();
      sub->add_option("--prior", options->prior, "full or none (default: none, as the challenge)")
          ->check(CLI::IsMember({"full", "none"}));
    }
    sub->callback([options, exit_code] { *exit_code = navbed::cli::RunImport(*options); });
  }
}

void AddReportCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<navbed::episode::ReportOptions>();
  CLI::App* command =
      app.add_subcommand("report", "Statistics of batch results, one row per group");
  command->add_option("files", options->files, "JSON Lines files from navbed batch")->required();
  command->add_option("--group-by", options->group_by,
                      "A record field (scenario, variant.KEY, ...); repeatable");
  command->add_option("--format", options->format, "md, csv or json");
  command->add_option("--pair", options->pair,
                      "KEY=A,B: paired comparison of two variants on the same seeds");
  command->add_option("--plots", options->plots_dir, "Also write SVG charts into this folder");
  command->add_option("--html", options->html_dir,
                      "Also write DIR/index.html: tables, charts, every episode, failure videos");
  command->add_option("--videos", options->videos_dir,
                      "With --html: the folder of navbed batch --videos-of failures (--video-dir)");
  command
      ->add_option("--duplicates", options->duplicates,
                   "error (default): refuse records that repeat a job (scenario, variant, seed); "
                   "first: keep the first of each")
      ->check(CLI::IsMember({"error", "first"}));
  command->callback([options, exit_code] { *exit_code = navbed::cli::RunReportCommand(*options); });
}

int Main(int argc, char** argv) {
  CLI::App app{
      "navbed: a testbed for mobile-robot navigation in changing environments.\n"
      "Exit codes: 0 success, 1 outcome failed --require-arrival, 2 bad input, "
      "3 internal error."};
  app.set_version_flag("--version", VersionText());
  app.require_subcommand(1);
  int exit_code = kExitUsage;
  AddValidateCommand(app, &exit_code);
  AddScenCommand(app, &exit_code);
  AddPlanCommand(app, &exit_code);
  AddRunCommand(app, &exit_code);
  AddRenderCommand(app, &exit_code);
  AddBatchCommand(app, &exit_code);
  AddReportCommand(app, &exit_code);
  AddImportCommand(app, &exit_code);
  try {
    app.parse(argc, argv);  // runs the parsed subcommand's callback
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : kExitUsage;
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const navbed::InputError& error) {
    std::cerr << error.what() << "\n";
    return kExitUsage;
  } catch (const navbed::CheckError& error) {
    std::cerr << "navbed: internal error: " << error.what() << "\n";
    return kExitInternal;
  } catch (const std::exception& error) {
    std::cerr << "navbed: internal error: " << error.what() << "\n";
    return kExitInternal;
  }
}
