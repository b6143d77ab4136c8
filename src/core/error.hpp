#pragma once
/// InputError: the channel for bad input (a scenario, a map, a flag). Each problem is one line
///   scenarios/maze.yaml:12:5: robot.max_speed_mps = -0.5: must be > 0
/// and a reader collects every problem it finds before throwing once. Thrown by readers and
/// validators, caught only in cli/main.cpp (exit code 2) and in tests.

#include <stdexcept>
#include <string>
#include <vector>

namespace navbed {

/// Where a value came from: a file with a 1-based line and column (0 when unknown), or a
/// command-line override such as "--set robot.radius_m=0.3".
struct SourceLocation {
  std::string file;  ///< path as the user gave it, or the override text
  int line = 0;      ///< 1-based; 0 when not known (whole-file problems)
  int column = 0;    ///< 1-based; 0 when not known

  /// "file:line:col", "file:line" or "file", whichever parts are known.
  std::string ToString() const;
};

/// One problem with the input: where, which field (dotted path, may be empty), the offending
/// value as written (may be empty), and the rule it breaks.
struct Problem {
  SourceLocation where;
  std::string field;  ///< e.g. "robot.max_speed_mps"
  std::string value;  ///< e.g. "-0.5"
  std::string rule;   ///< e.g. "must be > 0"

  /// "where: field = value: rule", leaving out the parts that are empty, with control bytes
  /// escaped (\x0a): always one line, whatever the input held.
  std::string ToString() const;
};

/// One or more problems; what() is their lines joined by '\n' (no trailing newline).
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Problem> problems);
  explicit InputError(Problem problem);
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

/// Collects problems and throws them together, so the user sees every mistake at once.
class ProblemList {
 public:
  void Add(Problem problem) { problems_.push_back(std::move(problem)); }
  void Add(SourceLocation where, std::string field, std::string value, std::string rule);
  bool empty() const { return problems_.empty(); }
  std::size_t size() const { return problems_.size(); }
  /// Throws InputError with every collected problem; does nothing when there are none.
  void ThrowIfAny() const;

 private:
  std::vector<Problem> problems_;
};

}  // namespace navbed
