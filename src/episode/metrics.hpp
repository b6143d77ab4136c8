#pragma once
/// The episode's measurements, accumulated as it runs: per physics step the ground truth
/// (travelled length, trajectory hash, clearance, danger time, turning), per control cycle the
/// sampled twist, clearance and the cycle's wall time; Finish() turns them into the result's
/// fields. Deterministic apart from the wall times.

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"

namespace navbed::episode {

struct EpisodeResult;

/// The BARN Challenge's score of one episode: success x OT / clip(T, 2 OT, 8 OT), OT =
/// reference_length_m / reference_speed_mps (the optimal time), T = time_s. At most 0.5 (an
/// arrival within twice the optimal time), 0 for any failure.
double BarnScore(bool success, double time_s, double reference_length_m,
                 double reference_speed_mps);

class MetricsAccumulator {
 public:
  /// `start` the robot's first pose, `clearance_m` its clearance there; `physics_hz` and
  /// `control_hz` the scenario's rates.
  MetricsAccumulator(const Pose2& start, double clearance_m, double physics_hz, double control_hz);
  /// After each physics step: the robot's pose and twist, its clearance.
  void OnPhysicsStep(const Pose2& pose, const Twist2& twist, double clearance_m);
  /// Every clearance of at least this records the same in OnPhysicsStep as any other (it lowers
  /// neither the least so far nor counts as danger), m: a caller may pass a lower bound there.
  double clearance_alike_from_m() const;
  /// After each control cycle: its twist, its clearance, the cycle's wall time.
  void OnControlCycle(const Twist2& twist, double clearance_m, double wall_ms);
  /// Fills the measured fields of `result` (path length, clearances, danger, turning,
  /// derivatives, control times and overruns, run hash; the efficiency needs outcome and
  /// shortest_path_m set).
  void Finish(EpisodeResult& result) const;

 private:
  double dt_, period_;
  Vec2 previous_;
  std::uint64_t hash_;
  double path_length_m_ = 0.0, min_clearance_m_, time_in_danger_s_ = 0.0, turning_rad_ = 0.0;
  std::vector<double> control_ms_, cycle_clearance_;
  std::vector<Twist2> cycle_twist_;
};

}  // namespace navbed::episode
