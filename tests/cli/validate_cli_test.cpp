// The `navbed validate` program end to end: every shipped file is accepted, and a catalogue
// of bad files each gives exit code 2 and exactly one clear line naming the file, never a
// crash or a hang (each run is under `timeout`, which would turn a hang into exit 124).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "cli/run_navbed.hpp"
#include "cli/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

using navbed::testing_support::RunNavbed;
using navbed::testing_support::RunResult;

class ValidateCli : public navbed::testing_support::ScratchDirTest {};

// Every scenario in scenarios/ and every map and .scen in assets/maps is accepted.
TEST_F(ValidateCli, AcceptsEveryShippedFile) {
  std::string files;
  int count = 0;
  for (const char* folder : {"/scenarios", "/assets/maps"}) {
    for (const auto& entry : fs::recursive_directory_iterator(std::string(NAVBED_SOURCE_DIR) + folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext == ".yaml" || ext == ".map" || ext == ".scen") {
        files += " '" + entry.path().string() + "'";
        ++count;
      }
    }
  }
  ASSERT_GE(count, 20);
  const RunResult result = RunNavbed("validate" + files);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(static_cast<int>(std::count(result.output.begin(), result.output.end(), '\n')), count);
  EXPECT_EQ(result.output.find("OK "), 0u) << result.output;
}

struct BadFile {
  const char* name;      // written into a fresh folder
  std::string contents;  // bytes of the file
  const char* reason;    // a phrase the one-line message must contain
  const char* named = nullptr;  // the file the message must name, when not this one
};

/// The "billion laughs" shape: ten aliases of ten aliases, `depth` deep (10^depth nodes from
/// under a kilobyte), then a sound scenario.
std::string NestedAliases(int depth) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= depth; ++k) {
    text += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [";
    for (int n = 0; n < 10; ++n) text += (n ? ", *a" : "*a") + std::to_string(k - 1);
    text += "]\n";
  }
  return text + "map: {rows: '...'}\nstart: {x_m: 0.5, y_m: 0.5}\ngoal: {x_m: 2.5, y_m: 0.5}\n";
}

std::string Garbage(std::size_t n) {
  std::mt19937 engine(1);
  std::string bytes(n, '\0');
  for (char& c : bytes) c = static_cast<char>(engine() & 0xff);
  return bytes;
}

// Each bad file: exit 2, one line, the file named, the reason given; no crash, no hang.
TEST_F(ValidateCli, RejectsEachBadFileWithOneClearLine) {
  Write("ok.pgm", "P5\n2 2\n255\n\xff\xff\xff\xff");
  Write("nonnumeric.pgm", "P5\nwide 2\n255\n");
  Write("short.pgm", "P5\n8 8\n255\n\xff\xff");
  const std::string scenario_tail = "start: {x_m: 0.5, y_m: 0.5}\ngoal: {x_m: 2.5, y_m: 0.5}\n";
  const BadFile files[] = {
      {"empty.yaml", "", "file is empty"},
      {"garbage.yaml", Garbage(4096), "is not a text file"},
      {"garbage.map", Garbage(4096), "is not a text file"},
      {"garbage.scen", Garbage(512), "is not a text file"},
      {"truncated.yaml", "map:\n  rows: |\n    ...\nstart: {x_m: 0.5, y_m: [0.5\n",
       "YAML syntax error"},
      {"duplicate.yaml", "map: {rows: '...'}\nmap: {rows: '...'}\n" + scenario_tail,
       "duplicate key"},
      {"header.map", "type hex\nheight 1\nwidth 1\nmap\n.\n", "must start with 'type octile'"},
      {"short_row.map", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n", "header's width 3"},
      {"long_row.map", "type octile\nheight 2\nwidth 3\nmap\n...\n....\n", "header's width 3"},
      {"height0.map", "type octile\nheight 0\nwidth 3\nmap\n", "must be at least 1"},
      {"huge.map", "type octile\nheight 2\nwidth 100000000\nmap\n", "must be at most 16384"},
      {"nonnumeric_pgm.yaml", "image: nonnumeric.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
       "must be a non-negative integer in the PGM header", "nonnumeric.pgm"},
      {"short_pgm.yaml", "image: short.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
       "the header says 8x8 pixels", "short.pgm"},
      {"nan.yaml", "map: {rows: '...'}\nstart: {x_m: .nan, y_m: 0.5}\ngoal: {x_m: 2.5, y_m: 0.5}\n",
       "start.x_m = .nan: must be a finite number"},
      {"inf.yaml", "map: {rows: '...'}\nrobot: {max_speed_mps: .inf}\n" + scenario_tail,
       "robot.max_speed_mps = .inf: must be a finite number"},
      {"negative_resolution.yaml", "map: {rows: '...', resolution_m: -1}\n" + scenario_tail,
       "map.resolution_m = -1: must be > 0"},
      {"negative_resolution_ros.yaml", "image: ok.pgm\nresolution: -0.05\norigin: [0, 0, 0]\n",
       "resolution = -0.05: must be > 0"},
      {"bad_version.scen", "version 9\n", "must start with 'version 1'"},
      {"unknown.txt", "hello\n", "unknown file kind"},
      {"laughs.yaml", NestedAliases(8), "expands to more than 1000000 nodes"},
      {"no_map_file.yaml", "map: {file: no_such_map.map}\n" + scenario_tail,
       "map.file = no_such_map.map: "},
  };
  for (const BadFile& file : files) {
    const std::string path = Write(file.name, file.contents);
    const RunResult result = RunNavbed("validate '" + path + "'");
    EXPECT_EQ(result.exit_code, 2) << file.name << ": " << result.output;
    EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1)
        << file.name << ": " << result.output;
    const std::string named = file.named ? (dir_ / file.named).string() : path;
    EXPECT_EQ(result.output.rfind(named, 0), 0u) << file.name << ": " << result.output;
    EXPECT_NE(result.output.find(file.reason), std::string::npos)
        << file.name << ": " << result.output;
  }
}

// A missing file and a directory are named with their reason.
TEST_F(ValidateCli, RejectsMissingFilesAndDirectories) {
  const std::string missing = (dir_ / "missing.yaml").string();
  RunResult result = RunNavbed("validate '" + missing + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.output, missing + ": cannot open: no such file\n");
  fs::create_directories(dir_ / "folder.yaml");
  result = RunNavbed("validate '" + (dir_ / "folder.yaml").string() + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.output, (dir_ / "folder.yaml").string() + ": is a directory, not a file\n");
}

// Usage errors exit 2; --help and --version exit 0.
TEST(NavbedCli, UsageErrorsExitTwoAndHelpExitsZero) {
  EXPECT_EQ(RunNavbed("").exit_code, 2);
  EXPECT_EQ(RunNavbed("frobnicate").exit_code, 2);
  EXPECT_EQ(RunNavbed("validate").exit_code, 2);
  EXPECT_EQ(RunNavbed("--help").exit_code, 0);
  const RunResult version = RunNavbed("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.output.rfind("navbed ", 0), 0u) << version.output;
  EXPECT_NE(version.output.find("single precision"), std::string::npos) << version.output;
}

}  // namespace

namespace {

// `navbed scen` keeps the DESIGN.md contract: one JSON object per .scen line, in order, with
// index, found, length, optimal, expanded, time_us; A* lengths equal the file's optima.
TEST(ScenCli, PrintsOneJsonLinePerScenarioLineWithTheOptimum) {
  const std::string scen = std::string(NAVBED_SOURCE_DIR) + "/assets/maps/movingai/arena.map.scen";
  const RunResult result = RunNavbed("scen '" + scen + "' --planner astar --format jsonl");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::istringstream lines(result.output);
  int index = 0;
  for (std::string line; std::getline(lines, line); ++index) {
    ASSERT_EQ(line.rfind("{\"expanded\":", 0), 0u) << line;
    ASSERT_NE(line.find("\"index\":" + std::to_string(index) + ","), std::string::npos) << line;
    ASSERT_NE(line.find("\"found\":true"), std::string::npos) << line;
    const auto field = [&](const std::string& name) {
      const std::size_t at = line.find("\"" + name + "\":");
      return std::stod(line.substr(at + name.size() + 3));
    };
    ASSERT_NEAR(field("length"), field("optimal"), 1e-5 * field("optimal")) << line;
    ASSERT_GE(field("time_us"), 0.0);
  }
  EXPECT_EQ(index, 160);
}

// `navbed plan` on the paper's scenario prints one table row per planner, and rejects a map
// file without --from/--to with exit 2.
TEST(PlanCli, PrintsTheTableAndRejectsMissingEndpoints) {
  const std::string root = NAVBED_SOURCE_DIR;
  const std::string svg = (fs::temp_directory_path() / ("navbed_plan_" + std::to_string(getpid()) + ".svg")).string();
  const RunResult table =
      RunNavbed("plan '" + root + "/scenarios/paper/static_20x20.yaml' --svg '" + svg + "'");
  ASSERT_EQ(table.exit_code, 0) << table.output;
  const char* const names[] = {"dijkstra", "bfs", "astar", "improved", "jps", "theta"};
  EXPECT_EQ(std::count(table.output.begin(), table.output.end(), '\n'), 1 + std::size(names))
      << table.output;
  std::ifstream figure(svg);
  const std::string text((std::istreambuf_iterator<char>(figure)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("<svg ", 0), 0u);
  for (const char* name : names) {
    EXPECT_NE(table.output.find(std::string("\n") + name + " "), std::string::npos) << name;
    EXPECT_NE(text.find(std::string(">") + name + "</text>"), std::string::npos) << name;
  }
  fs::remove(svg);
  const RunResult missing = RunNavbed("plan '" + root + "/assets/maps/movingai/arena.map' --from 1,11");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("needs --from X,Y and --to X,Y"), std::string::npos);
}

}  // namespace

namespace {

// `navbed run` keeps the DESIGN.md contract: a JSON result with its fields, the trace header,
// --require-arrival's exit code, and exit 2 before running when an output folder is missing.
TEST(RunCli, WritesTheResultAndTheTrace) {
  const std::string root = NAVBED_SOURCE_DIR;
  const fs::path dir = fs::temp_directory_path() / ("navbed_run_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string json = (dir / "r.json").string(), trace = (dir / "t.csv").string();
  const RunResult run = RunNavbed("run '" + root + "/scenarios/paper/static_20x20.yaml' --seed 1 --json '" +
                                  json + "' --trace '" + trace + "' --require-arrival");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("arrived"), std::string::npos) << run.output;
  std::ifstream json_in(json);
  const std::string text((std::istreambuf_iterator<char>(json_in)), std::istreambuf_iterator<char>());
  for (const char* field : {"scenario", "seed", "outcome", "collisions", "time_s", "path_length_m",
                            "min_clearance_m", "replans", "control_ms_mean", "control_ms_p99",
                            "wall_s", "real_time_factor"}) {
    EXPECT_NE(text.find(std::string("\"") + field + "\":"), std::string::npos) << field;
  }
  std::ifstream trace_in(trace);
  std::string header;
  std::getline(trace_in, header);
  EXPECT_EQ(header, "t_s,x_m,y_m,yaw_rad,v_mps,w_radps,wheel_left_radps,wheel_right_radps,"
                    "cmd_v_mps,cmd_w_radps,clearance_m");
  const RunResult missing = RunNavbed("run '" + root + "/scenarios/paper/static_20x20.yaml' --json '" +
                                      (dir / "no" / "r.json").string() + "'");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "no"));
  const RunResult short_time = RunNavbed("run '" + root + "/scenarios/paper/static_20x20.yaml' "
                                         "--set sim.time_limit_s=2 --require-arrival");
  EXPECT_EQ(short_time.exit_code, 1) << short_time.output;
  EXPECT_NE(short_time.output.find("timeout"), std::string::npos) << short_time.output;
  fs::remove_all(dir);
}

}  // namespace
