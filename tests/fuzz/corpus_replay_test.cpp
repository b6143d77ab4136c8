// Replays the committed fuzz corpus (tests/fuzz/corpus/<target>/: what libFuzzer found worth
// keeping, and every input that once crashed a reader) through the fuzz targets: each input
// must be accepted or rejected with one-line problems. Under the asan preset this is the
// sanitizer replay the reliability work asks for.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include "fuzz_targets.hpp"

namespace navbed::fuzz {

void PrintTo(const NamedTarget& target, std::ostream* out) { *out << target.name; }

namespace {

class FuzzCorpus : public ::testing::TestWithParam<NamedTarget> {};

TEST_P(FuzzCorpus, EveryInputIsAcceptedOrRejectedInOneLinePerProblem) {
  const std::filesystem::path folder =
      std::filesystem::path(NAVBED_SOURCE_DIR) / "tests/fuzz/corpus" / GetParam().name;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty()) << folder << " holds no input";
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto failure = CheckOne(GetParam().target, bytes);
    EXPECT_FALSE(failure.has_value()) << file << ": " << failure.value_or("");
  }
}

INSTANTIATE_TEST_SUITE_P(Readers, FuzzCorpus, ::testing::ValuesIn(kTargets),
                         [](const auto& test) { return std::string(test.param.name); });

}  // namespace
}  // namespace navbed::fuzz
