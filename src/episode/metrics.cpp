#include "episode/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "core/hash.hpp"
#include "episode/episode_runner.hpp"
#include "episode/statistics.hpp"

namespace navbed::episode {

MetricsAccumulator::MetricsAccumulator(const Pose2& start, double clearance_m, double physics_hz,
                                       double control_hz)
    : dt_(1.0 / physics_hz),
      period_(1.0 / control_hz),
      previous_(start.p_m),
      hash_(kFnv1aOffset),
      min_clearance_m_(clearance_m) {}

void MetricsAccumulator::OnPhysicsStep(const Pose2& pose, const Twist2& twist, double clearance_m) {
  path_length_m_ += (pose.p_m - previous_).norm();
  previous_ = pose.p_m;
  const double state[3] = {pose.p_m.x(), pose.p_m.y(), pose.yaw_rad};
  hash_ = Fnv1a(hash_, state, sizeof state);
  min_clearance_m_ = std::min(min_clearance_m_, clearance_m);
  if (clearance_m < kDangerDistanceM) time_in_danger_s_ += dt_;
  turning_rad_ += std::abs(twist.w_radps) * dt_;
}

double MetricsAccumulator::clearance_alike_from_m() const {
  return std::max(min_clearance_m_, kDangerDistanceM);
}

void MetricsAccumulator::OnControlCycle(const Twist2& twist, double clearance_m, double wall_ms) {
  control_ms_.push_back(wall_ms);
  cycle_clearance_.push_back(clearance_m);
  cycle_twist_.push_back(twist);
}

double BarnScore(bool success, double time_s, double reference_length_m,
                 double reference_speed_mps) {
  if (!success) return 0.0;
  const double optimal_s = reference_length_m / reference_speed_mps;
  return optimal_s / std::clamp(time_s, 2.0 * optimal_s, 8.0 * optimal_s);
}

void MetricsAccumulator::Finish(EpisodeResult& r) const {
  r.path_length_m = path_length_m_;
  r.min_clearance_m = min_clearance_m_;
  r.time_in_danger_s = time_in_danger_s_;
  r.total_turning_rad = turning_rad_;
  r.run_hash = hash_;
  r.p5_clearance_m = Percentile(cycle_clearance_, 0.05);
  if (r.outcome == Outcome::kArrived && r.path_length_m > 0)
    r.path_efficiency = r.shortest_path_m / r.path_length_m;
  // Derivatives from the control-cycle samples (finite differences at the control period).
  const std::vector<Twist2>& tw = cycle_twist_;
  double abs_alpha_sum = 0.0;
  for (std::size_t k = 1; k < tw.size(); ++k)
    abs_alpha_sum += std::abs(tw[k].w_radps - tw[k - 1].w_radps) / period_;
  if (tw.size() > 1)
    r.mean_abs_angular_accel_radps2 = abs_alpha_sum / static_cast<double>(tw.size() - 1);
  for (std::size_t k = 2; k < tw.size(); ++k) {
    // Third difference of position = second difference of the speed.
    const double jv = (tw[k].v_mps - 2.0 * tw[k - 1].v_mps + tw[k - 2].v_mps) / (period_ * period_);
    const double jw =
        (tw[k].w_radps - 2.0 * tw[k - 1].w_radps + tw[k - 2].w_radps) / (period_ * period_);
    r.linear_jerk_sq_integral += jv * jv * period_;
    r.angular_jerk_sq_integral += jw * jw * period_;
  }
  if (control_ms_.empty()) return;
  double sum = 0;
  for (double ms : control_ms_) sum += ms;
  r.control_ms_mean = sum / static_cast<double>(control_ms_.size());
  r.control_ms_p99 = Percentile(control_ms_, 0.99);
  const double period_ms = 1000.0 * period_;
  r.control_overruns = static_cast<int>(std::count_if(control_ms_.begin(), control_ms_.end(),
                                                      [&](double ms) { return ms > period_ms; }));
}

}  // namespace navbed::episode
