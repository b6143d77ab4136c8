#pragma once
// A gtest fixture with a folder of its own for each test, removed afterwards, for the tests
// that write files (the CLI, render and batch tests).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace navbed::testing_support {

class ScratchDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("navbed_" + std::to_string(::getpid()) + "_" + test->test_suite_name() + "_" + test->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  /// The path of `name` in the test's folder.
  std::string Out(const std::string& name) const { return (dir_ / name).string(); }
  /// Writes `bytes` to `name` in the test's folder; returns its path.
  std::string Write(const std::string& name, const std::string& bytes) const {
    const std::string path = Out(name);
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::filesystem::path dir_;
};

}  // namespace navbed::testing_support
