// Batch runs and their statistics (issue "Batch experiments"): records independent of the
// number of workers and of sharding, resume after SIGKILL without a lost or doubled job or a
// partial line, and the statistics against known values.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "cli/run_navbed.hpp"
#include "cli/scratch_dir.hpp"
#include "episode/statistics.hpp"

namespace navbed::episode {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using testing_support::RunNavbed;

const std::string kScenario = std::string(NAVBED_SOURCE_DIR) + "/scenarios/paper/fusion_unknown_obstacles.yaml";
// Short episodes: 6 s of sim time each.
const std::string kBatch = "batch '" + kScenario + "' --seeds 1-6 --vary planner.local=dwa,dwa_traditional --set sim.time_limit_s=6";

// Records by job, without the wall-time fields.
std::map<int, Json> Records(const std::vector<fs::path>& files) {
  std::map<int, Json> out;
  for (const fs::path& file : files) {
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
      Json r = Json::parse(line);
      for (const char* wall : {"wall_s", "setup_s", "metric_s", "real_time_factor", "cpu_s",
                               "control_ms_mean", "control_ms_p99"})
        r.erase(wall);
      const int job = r["job"].get<int>();
      EXPECT_EQ(out.count(job), 0u) << "job " << job << " twice";
      out[job] = r;
    }
  }
  return out;
}

class BatchCli : public testing_support::ScratchDirTest {
 protected:
  // Starts `navbed ARGS` (stderr to `stderr_file`), waits until `out` has `lines` lines,
  // sends `signal` and returns the wait status.
  int SignalOnceLinesAreThere(const std::string& args, const std::string& out, long lines, int signal,
                              const std::string& stderr_file) {
    const pid_t child = testing_support::SpawnNavbed(args, stderr_file);
    for (int k = 0; k < 600; ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      std::ifstream in(out);
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (std::count(text.begin(), text.end(), '\n') >= lines) break;
    }
    ::kill(child, signal);
    int status = 0;
    ::waitpid(child, &status, 0);
    return status;
  }
};

TEST_F(BatchCli, OneWorkerOrTwoGiveTheSameRecords) {
  ASSERT_EQ(RunNavbed(kBatch + " --jobs 1 --out '" + Out("one.jsonl") + "'").exit_code, 0);
  ASSERT_EQ(RunNavbed(kBatch + " --jobs 2 --out '" + Out("two.jsonl") + "'").exit_code, 0);
  const auto one = Records({Out("one.jsonl")}), two = Records({Out("two.jsonl")});
  ASSERT_EQ(one.size(), 12u);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one.at(0)["variant"]["planner.local"], "dwa");
  EXPECT_EQ(one.at(6)["variant"]["planner.local"], "dwa_traditional");
}

TEST_F(BatchCli, ThreeShardsMergedEqualTheWholeRun) {
  ASSERT_EQ(RunNavbed(kBatch + " --out '" + Out("all.jsonl") + "'").exit_code, 0);
  std::vector<fs::path> shards;
  for (int k = 0; k < 3; ++k) {
    const std::string file = Out(("shard" + std::to_string(k) + ".jsonl").c_str());
    ASSERT_EQ(RunNavbed(kBatch + " --shard " + std::to_string(k) + "/3 --jobs 1 --out '" + file + "'").exit_code, 0);
    shards.push_back(file);
  }
  EXPECT_EQ(Records(shards), Records({Out("all.jsonl")}));
}

TEST_F(BatchCli, KilledMidwayThenResumedRunsEveryJobOnce) {
  const std::string out = Out("resume.jsonl");
  // Kill it once some but not all lines are there.
  SignalOnceLinesAreThere(kBatch + " --set sim.time_limit_s=20 --jobs 2 --out '" + out + "'", out, 3, SIGKILL, "/dev/null");
  // Simulate the worst case as well: a half-written last line.
  { std::ofstream(out, std::ios::app) << "{\"job\": 99, \"trunc"; }
  const auto resumed = RunNavbed(kBatch + " --set sim.time_limit_s=20 --jobs 2 --out '" + out + "'");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("already in"), std::string::npos) << resumed.output;
  std::ifstream in(out);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const auto records = Records({out});  // fails on a doubled job or a bad line
  EXPECT_EQ(records.size(), 12u);
}

// The --set overrides are part of each job: a file resumed with the same ones skips every
// job, with another value it runs every job anew (the old navbed skipped them: its keys had no
// --set), and each record's variant holds them.
TEST_F(BatchCli, ASetOfOtherValuesRunsItsJobsAnew) {
  const std::string out = Out("sets.jsonl");
  const std::string batch = "batch '" + kScenario +
                            "' --seeds 1-2 --vary planner.local=dwa,dwa_traditional --set "
                            "sim.time_limit_s=6 --jobs 2 --out '" +
                            out + "'";
  ASSERT_EQ(RunNavbed(batch).exit_code, 0);
  const auto again = RunNavbed(batch);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("0 episodes run, 4 already in"), std::string::npos) << again.output;
  const auto other = RunNavbed(batch + " --set robot.max_speed_mps=0.5");
  ASSERT_EQ(other.exit_code, 0) << other.output;
  EXPECT_NE(other.output.find("4 episodes run, 0 already in"), std::string::npos) << other.output;
  std::ifstream in(out);
  int with_set = 0, lines = 0;
  for (std::string line; std::getline(in, line); ++lines) {
    const Json r = Json::parse(line);
    EXPECT_EQ(r["variant"]["sim.time_limit_s"], "6");
    if (r["variant"].contains("robot.max_speed_mps")) {
      EXPECT_EQ(r["variant"]["robot.max_speed_mps"], "0.5");
      EXPECT_NE(r["job_key"].get<std::string>().find("robot.max_speed_mps=0.5"), std::string::npos);
      ++with_set;
    }
  }
  EXPECT_EQ(lines, 8);
  EXPECT_EQ(with_set, 4);
}

// SIGINT stops taking new jobs: the running ones are written, the exit status is 130, the
// message says how to resume, and resuming completes the batch with every job once.
TEST_F(BatchCli, InterruptedThenResumed) {
  const std::string out = Out("int.jsonl");
  const std::string args = kBatch + " --set sim.time_limit_s=20 --jobs 2 --out '" + out + "'";
  const int status = SignalOnceLinesAreThere(args, out, 2, SIGINT, Out("stderr.txt"));
  ASSERT_TRUE(WIFEXITED(status));
  std::ifstream err(Out("stderr.txt"));
  const std::string message((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  if (WEXITSTATUS(status) == 130) {
    EXPECT_NE(message.find("run the same command again to resume"), std::string::npos) << message;
  } else {
    EXPECT_EQ(WEXITSTATUS(status), 0) << message;  // it had already finished
  }
  const std::size_t before = Records({out}).size();
  const auto resumed = RunNavbed(args);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(Records({out}).size(), 12u);
  EXPECT_LE(before, 12u);
}

// Two batches on one output file: the second finds it locked, exits 2 naming the file and the
// first's process, and writes nothing; the first finishes with every job once.
TEST_F(BatchCli, ASecondWriterOnTheSameFileIsRefused) {
  const std::string out = Out("locked.jsonl");
  // 80 jobs of 20 s sim on one worker: seconds of wall time, long enough for the second to
  // start while the first runs.
  const std::string args = "batch '" + kScenario +
                           "' --seeds 1-40 --vary planner.local=dwa,dwa_traditional " +
                           "--set sim.time_limit_s=20 --jobs 1 --out '" + out + "'";
  const pid_t first = testing_support::SpawnNavbed(args, "/dev/null");
  // Wait until the first has written a line: it holds the lock from before its first job.
  for (int k = 0; k < 600 && Records({out}).empty(); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const auto second = RunNavbed(args);
  int status = 0;
  ::waitpid(first, &status, 0);
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_EQ(second.output, out + ": is being written by another navbed batch (process " +
                               std::to_string(first) +
                               "); wait for it to finish, or write to another --out\n");
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(Records({out}).size(), 80u);  // fails on a doubled job
}

// Overlapping result files (a shard rerun into a second file, concatenated copies): the report
// refuses the repeated jobs by default, saying how many and where, and with --duplicates first
// counts each job once, as many episodes as there are jobs.
TEST_F(BatchCli, ReportRefusesRepeatedJobsUnlessToldToKeepTheFirst) {
  const std::string all = Out("all.jsonl"), shard = Out("shard1.jsonl");
  ASSERT_EQ(RunNavbed(kBatch + " --out '" + all + "'").exit_code, 0);
  ASSERT_EQ(RunNavbed(kBatch + " --shard 1/3 --out '" + shard + "'").exit_code,
            0);  // jobs 1, 4, 7, 10
  const auto refused = RunNavbed("report '" + all + "' '" + shard + "'");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_EQ(refused.output.rfind(shard + ":1:1: 4 record(s) repeat a job", 0), 0u)
      << refused.output;
  const auto kept =
      RunNavbed("report '" + all + "' '" + shard + "' --duplicates first --format json");
  ASSERT_EQ(kept.exit_code, 0) << kept.output;
  EXPECT_NE(kept.output.find("report: dropped 4 record(s)"), std::string::npos);
  const Json doc = Json::parse(kept.output.substr(kept.output.find('{')));
  int episodes = 0;
  for (const Json& group : doc["groups"]) episodes += group["episodes"].get<int>();
  EXPECT_EQ(episodes, 12);
}

// Failures get a video each (here every episode times out: 2 s of sim time), named by the
// job's settings (the --set here), and the report's --plots writes its three charts.
TEST_F(BatchCli, FailureVideosAndPlots) {
  const auto r = RunNavbed("batch '" + kScenario + "' --seeds 1-2 --set sim.time_limit_s=2 --videos-of failures --video-dir '" +
                           Out("videos") + "' --out '" + Out("f.jsonl") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(
      fs::exists(dir_ / "videos" / "fusion_unknown_obstacles_sim.time_limit_s-2_seed1.mp4"));
  EXPECT_TRUE(
      fs::exists(dir_ / "videos" / "fusion_unknown_obstacles_sim.time_limit_s-2_seed2.mp4"));
  const auto report = RunNavbed("report '" + Out("f.jsonl") + "' --plots '" + Out("plots") + "'");
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_NE(report.output.find("| 2 | 0.0 % [0.0, 65.8]"), std::string::npos) << report.output;  // Wilson 0/2
  for (const char* chart : {"success.svg", "time.svg", "success_by_obstacles.svg"}) {
    std::ifstream in(dir_ / "plots" / chart);
    std::string head(4, ' ');
    in.read(head.data(), 4);
    EXPECT_EQ(head, "<svg") << chart;
  }
}

// Known Wilson 95 % intervals (z = 1.96): 0/10 [0, 0.2775], 5/10 [0.2366, 0.7634], 10/10
// [0.7225, 1] (Newcombe 1998, computed by hand from the closed form).
TEST(Statistics, WilsonIntervalsOfKnownTables) {
  const Interval none = Wilson(0, 10), half = Wilson(5, 10), all = Wilson(10, 10);
  EXPECT_NEAR(none.lo, 0.0, 1e-12);
  EXPECT_NEAR(none.hi, 0.27753, 1e-4);
  EXPECT_NEAR(half.lo, 0.23659, 1e-4);
  EXPECT_NEAR(half.hi, 0.76341, 1e-4);
  EXPECT_NEAR(all.lo, 0.72247, 1e-4);
  EXPECT_NEAR(all.hi, 1.0, 1e-12);
}

// The bootstrap of a mean: a constant sample has a point interval; 1..100 (mean 50.5, sd
// 29.01) has about mean +- 1.96 sd / sqrt(100) = [44.8, 56.2]; the same seed gives the same
// interval, another seed a slightly different one.
TEST(Statistics, BootstrapMeanOnFixedSamples) {
  const Interval constant = BootstrapMean(std::vector<double>(20, 3.5), 500, 1);
  EXPECT_EQ(constant.lo, 3.5);
  EXPECT_EQ(constant.hi, 3.5);
  std::vector<double> ramp;
  for (int k = 1; k <= 100; ++k) ramp.push_back(k);
  const Interval a = BootstrapMean(ramp, 4000, 7), b = BootstrapMean(ramp, 4000, 7), c = BootstrapMean(ramp, 4000, 8);
  EXPECT_DOUBLE_EQ(a.estimate, 50.5);
  EXPECT_NEAR(a.lo, 50.5 - 1.96 * 29.011 / 10, 0.7);
  EXPECT_NEAR(a.hi, 50.5 + 1.96 * 29.011 / 10, 0.7);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_NE(a.lo, c.lo);
  EXPECT_TRUE(std::isnan(BootstrapMean({}).estimate));
}

// McNemar's exact test on hand-made tables: 10 against 2 discordant pairs gives
// 2 (C(12,0) + C(12,1) + C(12,2)) / 2^12 = 158 / 4096; 0 against 6 gives 2 / 64; a balanced
// table gives 1.
TEST(Statistics, McNemarOnHandMadeTables) {
  EXPECT_NEAR(McNemarExactP(10, 2), 158.0 / 4096.0, 1e-12);
  EXPECT_NEAR(McNemarExactP(2, 10), 158.0 / 4096.0, 1e-12);
  EXPECT_NEAR(McNemarExactP(0, 6), 2.0 / 64.0, 1e-12);
  EXPECT_EQ(McNemarExactP(5, 5), 1.0);
  EXPECT_EQ(McNemarExactP(0, 0), 1.0);
}

}  // namespace
}  // namespace navbed::episode
