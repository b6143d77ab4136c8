#pragma once
/// `navbed run SCENARIO [--seed N] [--json FILE] [--trace FILE.csv] [--set key=value]...
/// [--require-arrival]`: runs one episode headless (DESIGN.md contract) and prints a one-line
/// summary on stderr. Output files are written to a temporary name and renamed when complete.
/// Exit 0, or 1 when --require-arrival is given and the robot did not arrive, or 2 on bad input.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace navbed::cli {

struct RunOptions {
  std::string scenario;
  std::optional<std::uint64_t> seed;  ///< default: the scenario's seed
  std::string json_file;
  std::string trace_file;
  std::vector<std::string> overrides;
  bool require_arrival = false;
};

int RunRun(const RunOptions& options);

}  // namespace navbed::cli
