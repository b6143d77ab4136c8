#pragma once
/// `navbed validate FILE... [--set key=value]...`: reads each file by its kind (a scenario
/// .yaml, a ROS map .yaml, a Moving AI .map, a .scen with its map) and prints "OK file" on
/// stdout or every problem on stderr. Exit 0 when all are valid, 2 otherwise.

#include <string>
#include <vector>

namespace navbed::cli {

struct ValidateOptions {
  std::vector<std::string> files;
  std::vector<std::string> overrides;  ///< --set key.path=value, applied to scenario files
};

int RunValidate(const ValidateOptions& options);

}  // namespace navbed::cli
