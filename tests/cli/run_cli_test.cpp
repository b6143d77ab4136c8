// `navbed run` end to end, for what must hold whatever the episode: an output that cannot be
// written stops the command with exit 2 before the episode runs, and Ctrl-C mid-episode
// leaves no file at all (no result, no video, no hidden partial file) and exits 130.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "cli/run_navbed.hpp"
#include "cli/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

using navbed::testing_support::RunNavbed;

const std::string kScenario = "'" + std::string(NAVBED_SOURCE_DIR) + "/scenarios/paper/fusion_unknown_obstacles.yaml'";

class RunOutputs : public navbed::testing_support::ScratchDirTest {
 protected:
  std::size_t FilesInDir() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
};

// /proc takes no new files, even from root (for whom permission bits mean nothing), so it
// stands for an unwritable folder. Each case: exit 2, one line naming the flag, the path and
// the reason, and no episode summary (the episode did not run).
TEST_F(RunOutputs, UnwritableOutputStopsBeforeTheEpisodeRuns) {
  const struct {
    const char* flag;
    std::string path;
    const char* reason;
  } cases[] = {
      {"--json", "/proc/navbed-no-such-folder/r.json", "its folder does not exist"},
      {"--json", "/proc/navbed-r.json", "cannot write in its folder"},
      {"--trace", "/proc/navbed-t.csv", "cannot write in its folder"},
      {"--video", "/proc/navbed-v.mp4", "cannot write in its folder"},
      {"--snapshot", "/proc/navbed-s.png", "cannot write in its folder"},
      {"--json", dir_.string(), "is a directory"},
  };
  for (const auto& c : cases) {
    const auto r = RunNavbed("run " + kScenario + " " + c.flag + " '" + c.path + "'");
    EXPECT_EQ(r.exit_code, 2) << c.flag << " " << c.path << ": " << r.output;
    // "--json: /proc/navbed-r.json: cannot write in its folder: <the system's reason>"
    EXPECT_EQ(r.output.rfind(std::string(c.flag) + ": " + c.path + ": " + c.reason, 0), 0u) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_EQ(r.output.find("seed"), std::string::npos) << "the episode ran: " << r.output;
  }
  if (::geteuid() != 0) {  // as a user, a read-only folder too
    fs::create_directories(dir_ / "ro");
    fs::permissions(dir_ / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    const auto r = RunNavbed("run " + kScenario + " --json '" + (dir_ / "ro/r.json").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    fs::permissions(dir_ / "ro", fs::perms::owner_all);
  }
}

// Ctrl-C while the video is being encoded: exit 130, a message saying nothing was written,
// and an empty folder (the requested JSON, trace and video are not there, nor any partial or
// temporary file). The signal is sent once the encoder's hidden partial file exists, i.e.
// mid-episode.
TEST_F(RunOutputs, InterruptedRunLeavesNoFile) {
  const std::string args = "run " + kScenario + " --seed 7 --video '" + Out("v.mp4") + "' --json '" +
                           Out("r.json") + "' --trace '" + Out("t.csv") + "' --size 320x240";
  const std::string log = (fs::temp_directory_path() / ("navbed_run_log_" + std::to_string(::getpid()))).string();
  const pid_t child = navbed::testing_support::SpawnNavbed(args, log);
  bool started = false;
  for (int k = 0; k < 3000 && !started; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    // The encoder's hidden file, named after navbed's pid (sh execs navbed: the child's).
    started = fs::exists(dir_ / (".v.mp4.partial-" + std::to_string(child)));
  }
  ASSERT_TRUE(started) << "the video never started";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // some frames into the episode
  ::kill(child, SIGINT);
  int status = 0;
  ::waitpid(child, &status, 0);
  std::ifstream in(log);
  const std::string message((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::remove(log);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal instead of stopping: " << message;
  EXPECT_EQ(WEXITSTATUS(status), 130) << message;
  EXPECT_NE(message.find("interrupted"), std::string::npos) << message;
  EXPECT_NE(message.find("nothing written"), std::string::npos) << message;
  EXPECT_EQ(FilesInDir(), 0u);
}

}  // namespace

namespace navbed {
namespace {

// A crowd the spawn rules cannot place (200 pedestrians on CrowdNav's 4 m circle) is bad
// input found when the episode starts: exit 2, one line naming the file, the line of the
// field, the field, its value and the rule; from --set, the --set.
TEST(RunInput, ACrowdWithNoRoomNamesTheLineOfItsCount) {
  const std::string circle =
      std::string(NAVBED_SOURCE_DIR) + "/scenarios/crowd/circle_crossing.yaml";
  const auto r = testing_support::RunNavbed("run '" + circle + "' --set crowd.circle.count=200");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output.rfind("--set crowd.circle.count=200: crowd.circle.count = 200: no room", 0),
            0u)
      << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  // The same count in a file: its line.
  std::ifstream in(circle);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find("circle: {count: 5");
  ASSERT_NE(at, std::string::npos);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  text.replace(at, std::string("circle: {count: 5").size(), "circle: {count: 200");
  const std::string copy = (std::filesystem::temp_directory_path() /
                            ("navbed_crowd_" + std::to_string(::getpid()) + ".yaml"))
                               .string();
  std::ofstream(copy) << text;
  const auto f = testing_support::RunNavbed("run '" + copy + "'");
  std::filesystem::remove(copy);
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_EQ(f.output.rfind(copy + ":" + std::to_string(line) + ":", 0), 0u) << f.output;
  EXPECT_NE(f.output.find(": crowd.circle.count = 200: no room for agent"), std::string::npos)
      << f.output;
}

}  // namespace
}  // namespace navbed
