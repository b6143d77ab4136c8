// Golden run hashes (after Box2D's EXPECTED_HASH): every shipped scenario on seeds 1-3 must
// give the trajectory hash recorded in tests/episode/golden_run_hashes.txt, bit for bit. A
// refactor that changes none of navbed's behaviour leaves them all equal; a change that moves
// any trajectory fails here, and its commit must say why and regenerate them:
//
//   NAVBED_REGENERATE_GOLDEN=1 build/release/tests/regression_test
//   --gtest_filter='GoldenRunHashes.*'
//
// (rewrites the file from the current code; review the diff before committing it).

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>
#include <vector>

#include "episode/episode_runner.hpp"
#include "scenario/scenario_io.hpp"

namespace navbed::episode {
namespace {

const std::string kSource = std::string(NAVBED_SOURCE_DIR) + "/";
const std::string kGoldenFile = kSource + "tests/episode/golden_run_hashes.txt";
constexpr std::uint64_t kSeeds = 3;

struct Golden {
  std::string outcome;
  std::string hash;
};

/// Of the 150 BARN worlds (a benchmark, run by tools/barn), these two stand for the rest.
bool IsGoldenBarnWorld(const std::string& file) {
  return file == "scenarios/barn/world_0.yaml" || file == "scenarios/barn/world_100.yaml";
}

/// Every scenario file under scenarios/ (of scenarios/barn, two), relative to the
/// repository, sorted.
std::vector<std::string> ShippedScenarios() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kSource + "scenarios")) {
    const std::string file = std::filesystem::relative(entry.path(), kSource).generic_string();
    if (entry.path().extension() != ".yaml") continue;
    if (file.rfind("scenarios/barn/", 0) == 0 && !IsGoldenBarnWorld(file)) continue;
    files.push_back(file);
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string Hex(std::uint64_t value) {
  std::ostringstream out;
  out << std::hex << value;
  return out.str();
}

/// "file seed" -> what the golden file says.
std::map<std::string, Golden> ReadGolden() {
  std::map<std::string, Golden> golden;
  std::ifstream in(kGoldenFile);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string file, seed, outcome, hash;
    fields >> file >> seed >> outcome >> hash;
    golden[file + " " + seed] = Golden{outcome, hash};
  }
  return golden;
}

struct Job {
  std::string file;
  std::uint64_t seed;
  EpisodeResult result;
};

/// Every shipped scenario (ShippedScenarios) on seeds 1-3, with `overrides`, on two threads.
std::vector<Job> RunShipped(const std::vector<scenario::Override>& overrides = {}) {
  std::vector<Job> jobs;
  for (const std::string& file : ShippedScenarios()) {
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) jobs.push_back({file, seed, {}});
  }
  std::map<std::string, scenario::LoadedScenario> loaded;
  for (const Job& job : jobs) {
    if (!loaded.count(job.file))
      loaded.emplace(job.file, scenario::LoadScenario(kSource + job.file, overrides));
  }
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t k; (k = next++) < jobs.size();) {
      jobs[k].result = RunEpisode(loaded.at(jobs[k].file), jobs[k].seed);
    }
  };
  std::thread helper(work);
  work();
  helper.join();
  return jobs;
}

void ExpectGolden(const std::vector<Job>& jobs) {
  const std::map<std::string, Golden> golden = ReadGolden();
  ASSERT_EQ(golden.size(), jobs.size())
      << kGoldenFile << " lists other scenarios than scenarios/ holds";
  for (const Job& job : jobs) {
    const std::string key = job.file + " " + std::to_string(job.seed);
    SCOPED_TRACE(key);
    ASSERT_TRUE(golden.count(key)) << "not in " << kGoldenFile;
    EXPECT_EQ(job.result.outcome, golden.at(key).outcome);
    EXPECT_EQ(Hex(job.result.run_hash), golden.at(key).hash);
  }
}

TEST(GoldenRunHashes, EveryShippedScenarioOnSeeds1To3) {
  const std::vector<Job> jobs = RunShipped();
  if (std::getenv("NAVBED_REGENERATE_GOLDEN") != nullptr) {
    std::ofstream out(kGoldenFile);
    out << "# scenario seed outcome run_hash: regenerate with NAVBED_REGENERATE_GOLDEN=1 (see\n"
           "# tests/episode/golden_hashes_test.cpp); a commit that changes a line says why.\n";
    for (const Job& job : jobs) {
      out << job.file << ' ' << job.seed << ' ' << job.result.outcome << ' '
          << Hex(job.result.run_hash) << '\n';
    }
    GTEST_SKIP() << "regenerated " << kGoldenFile;
  }
  ExpectGolden(jobs);
}

// The physics steps that skip Bullet when no contact can begin (sim.contact_free_steps) do
// what Bullet's would: with Bullet stepping every time, every run is the same to the bit.
TEST(GoldenRunHashes, AreTheSameWithBulletSteppingEveryTime) {
  if (std::getenv("NAVBED_REGENERATE_GOLDEN") != nullptr) GTEST_SKIP() << "regenerating";
  ExpectGolden(RunShipped({scenario::Override{"sim.contact_free_steps=false"}}));
}

}  // namespace
}  // namespace navbed::episode
