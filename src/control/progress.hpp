#pragma once
/// The fusion planner's three watchdogs (after Nav2's progress checker and its oscillation
/// check): a ProgressChecker that says when the remaining path length has not fallen by a
/// step for a while, an OscillationDetector that says when the commanded turn keeps flipping
/// while the robot stays put, and a RestDetector that says when the local planner keeps the
/// robot at rest though it could drive. Each starts a recovery. Pure; deterministic.

#include <deque>

#include "core/geometry.hpp"

namespace navbed::control {

/// Progress = the remaining path length falling by at least step_m below its best so far.
class ProgressChecker {
 public:
  ProgressChecker(double step_m, double timeout_s) : step_m_(step_m), timeout_s_(timeout_s) {}
  /// The next Update() sets the baseline (a new path is not progress).
  void Rebaseline() { rebaseline_ = true; }
  /// Starts the clock again at `t_s` (a recovery is given time to work).
  void Restart(double t_s) { last_progress_s_ = t_s; }
  /// True when `remaining_m` is progress.
  bool Update(double remaining_m, double t_s);
  /// No progress for more than timeout_s.
  bool Stalled(double t_s) const { return t_s - last_progress_s_ > timeout_s_; }
  double timeout_s() const { return timeout_s_; }

 private:
  double step_m_, timeout_s_;
  bool rebaseline_ = true;
  double best_remaining_m_ = 0.0;
  double last_progress_s_ = 0.0;
};

/// One control cycle as the oscillation detector remembers it.
struct CommandSample {
  double t_s;
  Vec2 p_m;
  double w_radps;
};

/// Over `history` (oldest first, spanning at least 90% of `window_s` before `now_s`) the
/// commanded turn changed direction at least `flips` times (turns slower than 0.1 rad/s
/// ignored) while the robot stayed within `radius_m` of `p_m`.
bool Oscillating(const std::deque<CommandSample>& history, double now_s, const Vec2& p_m,
                 double window_s, int flips, double radius_m);

class OscillationDetector {
 public:
  OscillationDetector(double window_s, int flips, double radius_m)
      : window_s_(window_s), flips_(flips), radius_m_(radius_m) {}
  /// Remembers this cycle's command; forgets what is older than the window.
  void Record(double t_s, const Vec2& p_m, double w_radps);
  bool Oscillating(double t_s, const Vec2& p_m) const {
    return control::Oscillating(history_, t_s, p_m, window_s_, flips_, radius_m_);
  }
  void Clear() { history_.clear(); }

 private:
  double window_s_;
  int flips_;
  double radius_m_;
  std::deque<CommandSample> history_;
};

/// Turns slower than this are no turn to the watchdogs, rad/s; speeds slower than this no
/// motion, m/s.
inline constexpr double kSlowTurnRadps = 0.1;
inline constexpr double kSlowSpeedMps = 0.01;
/// Whether `command`, from `twist`, keeps the robot at rest: both slower than kSlowSpeedMps
/// and kSlowTurnRadps.
bool AtRest(const Twist2& twist, const Twist2& command);

/// The local planner stayed at rest by choice for `hold_s` in a row: each cycle the robot was
/// at rest and the command kept it so (AtRest) while some command could have driven it, and
/// nothing moving was tracked (it might be waited for). In a world that stands still the next
/// cycle sees what this one saw, so a memoryless planner is in a minimum of its costs it will
/// not leave (the DWA from rest beside an obstacle the path goes round: every forward arc
/// leaves the path, and the path term outweighs the speed term); waiting out the progress
/// timeout would only cost time.
class RestDetector {
 public:
  explicit RestDetector(double hold_s) : hold_s_(hold_s) {}
  /// This cycle: whether the robot rests by choice (see above).
  void Record(double t_s, bool resting_by_choice);
  bool Resting(double t_s) const { return resting_ && t_s - since_s_ >= hold_s_; }
  void Clear() { resting_ = false; }

 private:
  double hold_s_;
  bool resting_ = false;
  double since_s_ = 0.0;
};

}  // namespace navbed::control
