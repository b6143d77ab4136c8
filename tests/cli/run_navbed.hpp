#pragma once
// Runs the navbed binary (NAVBED_BINARY) under `timeout`, so that a hang becomes exit 124,
// with stdout and stderr captured together. For the end-to-end tests.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <string>

namespace navbed::testing_support {

struct RunResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

/// `wrapper` runs navbed under another command (say "env PATH=/x").
inline RunResult RunNavbed(const std::string& arguments, const std::string& wrapper = "") {
  const std::string command =
      "timeout 120 " + wrapper + " '" + std::string(NAVBED_BINARY) + "' " + arguments + " 2>&1";
  RunResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (std::size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

/// Starts `navbed ARGUMENTS` in the background with stderr to `stderr_file`; returns its pid
/// (the caller signals and waits for it).
inline pid_t SpawnNavbed(const std::string& arguments, const std::string& stderr_file) {
  const pid_t child = ::fork();
  if (child == 0) {
    const std::string command =
        "exec '" + std::string(NAVBED_BINARY) + "' " + arguments + " 2>'" + stderr_file + "'";
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return child;
}

}  // namespace navbed::testing_support
