#pragma once
/// The moving obstacles a local planner predicts over its horizon: each track (position,
/// velocity, radius, as of the control cycle) moves at constant velocity, its disc grown by
/// `growth` times the distance it is predicted to walk (what constant velocity does not know:
/// a pedestrian turns, slows) plus a fixed `margin_m`. A standing track does not grow: a disc
/// that grew by the second would reach a robot standing beside it, and freeze it there. The DWA checks each rollout pose at
/// time t against the discs at t (control/rollout.hpp), so Vd's braking distance and every
/// critic that reads the rollout's clearance see the predicted obstacles. Pure; SI units.

#include <algorithm>
#include <vector>

#include "core/geometry.hpp"
#include "core/tracked_obstacle.hpp"

namespace navbed::control {

struct PredictionConfig {
  double growth = 0.1;  ///< growth of each predicted disc's radius per metre it walks
  double margin_m = 0.05;   ///< added to each track's radius
  /// A gap below this to a predicted disc is a conflict (Rollout::time_to_conflict_s, the
  /// time_to_collision critic): CrowdNav's discomfort distance.
  double comfort_m = 0.2;
  /// How far ahead the moving obstacles are checked, s: each rollout's arc is continued (the
  /// same command) beyond its own horizon to this, for them alone. A pedestrian closing at 2 m/s
  /// needs seconds of warning that a robot whose window widens by tenths per cycle can act on;
  /// 5 s is the time horizon pedestrians plan with in ORCA and CrowdNav. (On 100 circle
  /// crossings with the time_to_collision critic: 2 s 59 % arrivals, 3 s 78 %, 4 s 85 %, 5 s 96 %,
  /// 6 s 98 %, 8 s 96 %.)
  double horizon_s = 5.0;
};

class Prediction {
 public:
  Prediction() = default;
  Prediction(std::vector<TrackedObstacle> tracks, PredictionConfig config)
      : tracks_(std::move(tracks)), config_(config) {
    for (const TrackedObstacle& track : tracks_) speed_.push_back(track.v_mps.norm());
  }

  bool empty() const { return tracks_.empty(); }
  const std::vector<TrackedObstacle>& tracks() const { return tracks_; }
  const PredictionConfig& config() const { return config_; }
  /// The radius of track `k`'s predicted disc `t_s` ahead: grown as it walks, and by two
  /// standard deviations of its position and of where its velocity takes it.
  double RadiusAt(std::size_t k, double t_s) const {
    const TrackedObstacle& track = tracks_[k];
    return track.radius_m + config_.margin_m + config_.growth * speed_[k] * t_s +
           2.0 * (track.position_std_m + track.velocity_std_mps * t_s);
  }
  /// Whether a disc of `radius_m` at `p` comes within `gap_m` (0: touches) of a predicted disc
  /// `t_s` ahead. No square root.
  bool Within(const Vec2& p, double t_s, double radius_m, double gap_m) const {
    for (std::size_t k = 0; k < tracks_.size(); ++k) {
      if (TrackWithin(k, p, t_s, radius_m, gap_m)) return true;
    }
    return false;
  }
  /// The first of `n` positions (position i at (i + 1) * step_s ahead, moving at most
  /// `speed_mps` between them, as along a rollout's arc) that is Within() `gap_m`, searching
  /// from `from`; n when none is. Exactly Within() at each position in turn: a block of steps
  /// is skipped for a track only when even the farthest the two could come towards each other
  /// within it leaves them apart.
  int FirstWithin(const Vec2* positions, int n, int from, double step_s, double speed_mps,
                  double radius_m, double gap_m) const {
    constexpr int kBlock = 8;
    int first = n;
    for (std::size_t k = 0; k < tracks_.size(); ++k) {
      for (int a = from; a < first; a += kBlock) {
        const int b = std::min(a + kBlock, first) - 1;  // the block's last position
        const double ta = (a + 1) * step_s, span = (b - a) * step_s;
        const double apart = (positions[a] - tracks_[k].p_m - ta * tracks_[k].v_mps).norm();
        const double reach = RadiusAt(k, (b + 1) * step_s) + radius_m + gap_m;
        if (apart > reach + span * (speed_mps + speed_[k]) + 1e-9) continue;
        for (int i = a; i <= b; ++i) {
          if (TrackWithin(k, positions[i], (i + 1) * step_s, radius_m, gap_m)) {
            first = i;
            break;
          }
        }
      }
    }
    return first;
  }

 private:
  bool TrackWithin(std::size_t k, const Vec2& p, double t_s, double radius_m, double gap_m) const {
    const double reach = RadiusAt(k, t_s) + radius_m + gap_m;
    return (p - tracks_[k].p_m - t_s * tracks_[k].v_mps).squaredNorm() <= reach * reach;
  }

  std::vector<TrackedObstacle> tracks_;
  std::vector<double> speed_;  ///< each track's
  PredictionConfig config_;
};

}  // namespace navbed::control
