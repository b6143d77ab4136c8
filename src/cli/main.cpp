// The navbed program: argument parsing for every subcommand (CLI11 is included in this file
// only, since it costs seconds per translation unit), then a call into the subcommand's file.
// Exit codes (DESIGN.md): 0 success, 1 a run whose outcome failed --require-arrival, 2 bad
// input or usage, 3 an internal error (a bug: please report it with the command line).

#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/batch_command.hpp"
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

int Main(int argc, char** argv) {
  CLI::App app{"navbed: a testbed for mobile-robot navigation in changing environments.\n"
               "Exit codes: 0 success, 1 outcome failed --require-arrival, 2 bad input, "
               "3 internal error."};
  app.set_version_flag("--version", VersionText());
  app.require_subcommand(1);

  navbed::cli::ValidateOptions validate;
  CLI::App* validate_command =
      app.add_subcommand("validate", "Check scenario, map and .scen files; print OK or every problem");
  validate_command->add_option("files", validate.files, "Scenario .yaml, ROS map .yaml, .map or .scen")
      ->required();
  validate_command->add_option("--set", validate.overrides,
                               "Override a scenario key, e.g. --set robot.radius_m=0.3");

  navbed::cli::ScenOptions scen;
  CLI::App* scen_command =
      app.add_subcommand("scen", "Run every line of a Moving AI .scen file through a planner");
  scen_command->add_option("file", scen.scen_file, "Moving AI scenario file (.scen)")->required();
  scen_command->add_option("--map", scen.map_file,
                           "The .map (default: the path the lines name, else FILE without .scen)");
  const std::vector<std::string> planners = navbed::planning::GlobalPlannerNames();
  std::vector<std::string> planners_or_all = planners;
  planners_or_all.push_back("all");
  scen_command->add_option("--planner", scen.planner, JoinNames(planners))
      ->check(CLI::IsMember(planners))
      ->capture_default_str();
  scen_command->add_option("--format", scen.format, "jsonl (one object per line) or summary")
      ->check(CLI::IsMember({"jsonl", "summary"}))
      ->capture_default_str();
  scen_command->add_flag("--smooth", scen.smooth, "Also smooth each path (adds smoothed_length)");
  scen_command->add_option("--clearance", scen.clearance_m,
                           "Smoothing safety distance in cells (Moving AI cells are 1 m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();

  navbed::cli::PlanOptions plan;
  CLI::App* plan_command = app.add_subcommand(
      "plan", "Plan on a scenario's known map (or a map with --from/--to) and compare planners");
  plan_command->add_option("file", plan.file, "Scenario .yaml, or a .map / ROS .yaml map")
      ->required();
  plan_command->add_option("--from", plan.from, "Start cell X,Y in the map file's indexing");
  plan_command->add_option("--to", plan.to, "Goal cell X,Y in the map file's indexing");
  plan_command->add_option("--planner", plan.planner, JoinNames(planners_or_all))
      ->check(CLI::IsMember(planners_or_all))
      ->capture_default_str();
  plan_command->add_option("--format", plan.format, "table (the paper's Table 1) or json")
      ->check(CLI::IsMember({"table", "json"}))
      ->capture_default_str();
  plan_command->add_option("--set", plan.overrides, "Override a scenario key");
  plan_command->add_option("--connectivity", plan.connectivity,
                           "8 (default, Moving AI rules) or 4 (dijkstra, bfs, astar only)")
      ->check(CLI::IsMember({4, 8}));
  plan_command->add_option("--svg", plan.svg, "Write a figure like the paper's Figure 4 (SVG)");
  plan_command->add_option("--clearance", plan.clearance_m,
                           "Smoothing safety distance, m (default: robot radius + 0.1, or 0 on a map)")
      ->check(CLI::NonNegativeNumber);

  navbed::cli::RunOptions run;
  std::uint64_t run_seed = 0;
  double run_snapshot_at = 0.0;
  CLI::App* run_command = app.add_subcommand("run", "Run one episode headless");
  run_command->add_option("scenario", run.scenario, "Scenario .yaml")->required();
  CLI::Option* seed_option = run_command->add_option("--seed", run_seed, "Episode seed (default: the scenario's)");
  run_command->add_option("--json", run.json_file, "Write the result as JSON");
  run_command->add_option("--trace", run.trace_file, "Write one CSV row per control cycle");
  run_command->add_option("--set", run.overrides, "Override a scenario key");
  run_command->add_flag("--require-arrival", run.require_arrival, "Exit 1 unless the robot arrived");
  run_command->add_option("--video", run.video_file, "Write an H.264 MP4 of the episode (needs ffmpeg)");
  run_command->add_option("--view", run.view, "top (orthographic, the paper's style) or chase");
  run_command->add_option("--size", run.size, "Frame size WxH, even numbers (default 1280x720)");
  run_command->add_option("--fps", run.fps, "Video frames per second (default 30)");
  run_command->add_option("--speed", run.speed, "Seconds of sim time per second of video (default 1)");
  run_command->add_option("--snapshot", run.snapshot_file, "Write the final frame as PNG");
  CLI::Option* snapshot_at = run_command->add_option("--snapshot-at", run_snapshot_at,
                                                      "Take the snapshot at this sim time instead, s");
  run_command->add_option(
      "--replay", run.replay_file,
      "Also write the episode as one self-contained HTML page with a time slider");
  run_command->add_option("--figure", run.figure_file,
                          "Write the paper's Figure 5: four panels (before, bypassing, after, arrived)");

  navbed::cli::RenderOptions render;
  std::uint64_t render_seed = 0;
  CLI::App* render_command = app.add_subcommand("render", "Draw a scenario's initial state with its global plan");
  render_command->add_option("scenario", render.scenario, "Scenario .yaml")->required();
  render_command->add_option("--png", render.png_file, "The PNG to write")->required();
  CLI::Option* render_seed_option = render_command->add_option("--seed", render_seed, "Episode seed");
  render_command->add_option("--view", render.view, "top or chase");
  render_command->add_option("--size", render.size, "Image size WxH (default 1280x720)");
  render_command->add_option("--set", render.overrides, "Override a scenario key");

  navbed::cli::BatchCliOptions batch;
  CLI::App* batch_command = app.add_subcommand("batch", "Run scenarios x seeds x variants on a worker pool into JSON Lines");
  batch_command->add_option("scenarios", batch.scenarios, "Scenario .yaml files")->required();
  batch_command->add_option("--seeds", batch.seeds, "Seed range A-B (default 1-10)");
  batch_command->add_option("--jobs", batch.jobs, "Worker threads (default: the number of cores)");
  batch_command->add_option("--vary", batch.vary, "key=v1,v2,...: run every value (cross product over --vary)");
  batch_command->add_option("--variant", batch.variants, "'k1=v1;k2=v2': a named combination of settings; repeatable");
  batch_command->add_option("--set", batch.overrides, "Override a scenario key in every job");
  batch_command->add_option("--shard", batch.shard, "K/N: run every N-th job starting at K");
  batch_command->add_option("--out", batch.out, "The JSON Lines file (appended; resumable)")->required();
  batch_command->add_option("--videos-of", batch.videos_of, "failures: render every episode that did not arrive");
  batch_command->add_option("--video-dir", batch.video_dir, "Where --videos-of writes its MP4s");
  navbed::episode::ReportOptions report;
  CLI::App* report_command = app.add_subcommand("report", "Statistics of batch results, one row per group");
  report_command->add_option("files", report.files, "JSON Lines files from navbed batch")->required();
  report_command->add_option("--group-by", report.group_by, "A record field (scenario, variant.KEY, ...); repeatable");
  report_command->add_option("--format", report.format, "md, csv or json");
  report_command->add_option("--pair", report.pair, "KEY=A,B: paired comparison of two variants on the same seeds");
  report_command->add_option("--plots", report.plots_dir, "Also write SVG charts into this folder");
  report_command->add_option(
      "--html", report.html_dir,
      "Also write DIR/index.html: tables, charts, every episode, failure videos");
  report_command->add_option(
      "--videos", report.videos_dir,
      "With --html: the folder of navbed batch --videos-of failures (--video-dir)");
  report_command
      ->add_option("--duplicates", report.duplicates,
                   "error (default): refuse records that repeat a job (scenario, variant, seed); "
                   "first: keep the first of each")
      ->check(CLI::IsMember({"error", "first"}));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : kExitUsage;
  }
  if (validate_command->parsed()) return navbed::cli::RunValidate(validate);
  if (scen_command->parsed()) return navbed::cli::RunScen(scen);
  if (plan_command->parsed()) return navbed::cli::RunPlan(plan);
  if (run_command->parsed()) {
    if (seed_option->count() > 0) run.seed = run_seed;
    if (snapshot_at->count() > 0) run.snapshot_at_s = run_snapshot_at;
    return navbed::cli::RunRun(run);
  }
  if (batch_command->parsed()) return navbed::cli::RunBatchCommand(batch);
  if (report_command->parsed()) return navbed::cli::RunReportCommand(report);
  if (render_command->parsed()) {
    if (render_seed_option->count() > 0) render.seed = render_seed;
    return navbed::cli::RunRender(render);
  }
  return kExitUsage;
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
