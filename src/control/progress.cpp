#include "control/progress.hpp"

#include <algorithm>
#include <cmath>

namespace navbed::control {

bool ProgressChecker::Update(double remaining_m, double t_s) {
  if (rebaseline_) {
    best_remaining_m_ = remaining_m;
    rebaseline_ = false;
    return false;
  }
  if (remaining_m >= best_remaining_m_ - step_m_) return false;
  best_remaining_m_ = remaining_m;
  last_progress_s_ = t_s;
  return true;
}

bool Oscillating(const std::deque<CommandSample>& history, double now_s, const Vec2& p_m,
                 double window_s, int flips, double radius_m) {
  if (history.empty() || now_s - history.front().t_s < 0.9 * window_s) return false;
  int count = 0;
  double last_sign = 0.0;
  double spread = 0.0;
  for (const CommandSample& s : history) {
    spread = std::max(spread, (s.p_m - p_m).norm());
    if (std::abs(s.w_radps) < kSlowTurnRadps) continue;
    const double sign = s.w_radps > 0 ? 1.0 : -1.0;
    if (last_sign != 0.0 && sign != last_sign) ++count;
    last_sign = sign;
  }
  return count >= flips && spread < radius_m;
}

void OscillationDetector::Record(double t_s, const Vec2& p_m, double w_radps) {
  history_.push_back(CommandSample{t_s, p_m, w_radps});
  while (!history_.empty() && t_s - history_.front().t_s > window_s_) history_.pop_front();
}

void RestDetector::Record(double t_s, bool resting_by_choice) {
  if (!resting_by_choice) {
    resting_ = false;
  } else if (!resting_) {
    resting_ = true;
    since_s_ = t_s;
  }
}

bool AtRest(const Twist2& twist, const Twist2& command) {
  const auto slow = [](const Twist2& t) {
    return std::abs(t.v_mps) < kSlowSpeedMps && std::abs(t.w_radps) < kSlowTurnRadps;
  };
  return slow(twist) && slow(command);
}

}  // namespace navbed::control
