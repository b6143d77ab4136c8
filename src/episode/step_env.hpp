#pragma once
/// The reinforcement-learning view of an episode (what navbed.Env and navbed.VectorEnv wrap):
/// reset to a seed, step one control period with an action, observe. No Python here: the
/// Python module binds these, and VectorStepEnv steps several in C++ threads.
///
/// Observation (float32, robot frame: x ahead, y to the left): the last scan delivered to the
/// planner (its ranges, one per beam, max range where nothing was hit), the goal relative to
/// the robot (x, y, m), the robot's twist (v m/s, w rad/s), and optionally the rolling window
/// as a north-up image (uint8, 255 blocked, 0 free, `window_cells` square, centred on the
/// robot, cell size the window's own), and optionally the planner's tracks of moving bodies
/// (tracker.source truth or lidar; none: no rows): `max_tracks` rows of kTrackFields floats,
/// nearest first, each (valid 1, x, y, vx, vy, radius) in the robot frame (the velocity the
/// world's, turned into that frame), as predicted to now; rows beyond the tracks all 0.
///
/// Actions are clipped into the box the robot can drive, then passed to the wheels: `twist`
/// (v, w) in [-max_speed, max_speed] x [-max_yaw_rate, max_yaw_rate] (robot.*; backwards as
/// fast as forwards), `wheels` (left, right rad/s) in +-(the motors' wheel-speed limit, or
/// robot.max_speed_mps / wheel_radius_m). The motors' ramps and limits then apply as always.
/// A non-finite action is an InputError.
///
/// terminated: the episode ended other than by its time limit (arrived, collision, stuck when
/// the expert was asked, sim_invalid, no_path); truncated: it reached sim.time_limit_s.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "episode/episode_runner.hpp"
#include "scenario/scenario.hpp"
#include "sim/wheel_motors.hpp"

namespace navbed::episode {

enum class ActionKind { kTwist, kWheels };

struct StepEnvConfig {
  ActionKind action = ActionKind::kTwist;
  /// Side of the window image, cells; 0: no window in the observation.
  int window_cells = 0;
  /// Rows of tracks in the observation; 0: no tracks.
  int max_tracks = 0;
};

/// Floats per track row in the observation: valid, x, y, vx, vy, radius.
inline constexpr int kTrackFields = 6;

/// Where a step left the episode.
struct StepStatus {
  bool terminated = false;
  bool truncated = false;
};

class StepEnv {
 public:
  StepEnv(std::shared_ptr<const scenario::LoadedScenario> loaded, StepEnvConfig config);

  /// A new episode with `seed`; the observation is its first control cycle's.
  void Reset(std::uint64_t seed);
  /// One control period with the action (clipped, see above); throws InputError for a
  /// non-finite one. Stepping an ended episode is a logic error (a CHECK).
  StepStatus Step(double a0, double a1);
  /// The fusion planner's command now, as an action of this env's kind (for imitation).
  std::array<double, 2> ExpertAction();

  bool running() const { return episode_ && episode_->running(); }
  const Episode& episode() const { return *episode_; }
  Episode& episode() { return *episode_; }
  std::uint64_t seed() const { return seed_; }
  const StepEnvConfig& config() const { return config_; }
  const scenario::LoadedScenario& loaded() const { return *loaded_; }

  int beams() const;
  std::array<double, 2> action_low() const;
  std::array<double, 2> action_high() const;
  double max_range_m() const;
  double distance_to_goal_m() const;

  /// The observation into caller buffers of beams(), 2, 2, window_cells^2 bytes and max_tracks
  /// x kTrackFields floats (window and tracks may be null when not observed).
  void Observe(float* scan, float* goal, float* twist, std::uint8_t* window,
               float* tracks = nullptr) const;

 private:
  Twist2 TwistOfAction(double a0, double a1) const;

  std::shared_ptr<const scenario::LoadedScenario> loaded_;
  StepEnvConfig config_;
  std::unique_ptr<Episode> episode_;
  std::uint64_t seed_ = 0;
};

/// The observation of `episode` as it stands (see the top of this file) into buffers of
/// scenario.lidar.beams, 2, 2, window_cells^2 and max_tracks x kTrackFields floats / bytes
/// (window and tracks may be null when not observed).
void ObserveEpisode(const Episode& episode, int window_cells, float* scan, float* goal,
                    float* twist, std::uint8_t* window, int max_tracks = 0,
                    float* tracks = nullptr);

/// n StepEnvs stepped together by `threads` threads (the caller's and threads - 1 workers
/// that live as long as this object; env k always on thread k mod threads). Each env auto-resets
/// when its episode ends, as Gymnasium's vector API does (before 1.0): the observation returned is
/// the new episode's first, the ended episode's result is kept for the caller (last_result).
class VectorStepEnv {
 public:
  VectorStepEnv(std::shared_ptr<const scenario::LoadedScenario> loaded, StepEnvConfig config,
                int n, int threads);
  ~VectorStepEnv();
  VectorStepEnv(const VectorStepEnv&) = delete;
  VectorStepEnv& operator=(const VectorStepEnv&) = delete;

  int size() const { return static_cast<int>(envs_.size()); }
  StepEnv& env(int k) { return *envs_[k]; }
  /// Resets env k to seeds[k] (all of them, in parallel).
  void Reset(const std::vector<std::uint64_t>& seeds);
  /// Where Step writes, row k for env k: the observation (beams, 2, 2, window_cells^2,
  /// max_tracks x kTrackFields per row; window and tracks may be null), the distance to the goal,
  /// and for an env whose episode ended the final observation before its reset (final_*, same
  /// shapes; may be null).
  struct Output {
    float *scan = nullptr, *goal = nullptr, *twist = nullptr;
    std::uint8_t* window = nullptr;
    float* tracks = nullptr;
    double* distance_m = nullptr;
    float *final_scan = nullptr, *final_goal = nullptr, *final_twist = nullptr;
    std::uint8_t* final_window = nullptr;
    float* final_tracks = nullptr;
    double* final_distance_m = nullptr;
  };
  /// Steps every env with its action (actions[2k], actions[2k+1]); an ended env is reset to
  /// next_seeds[k] and its result kept (an env whose episode ended at its reset, with no
  /// path, say, ends in this step, terminated). Actions are all checked before any env steps.
  void Step(const double* actions, const std::vector<std::uint64_t>& next_seeds,
            std::vector<StepStatus>& status, const Output& out);
  /// Every env's observation as it stands, into rows of `out` (the final_* are not written).
  void Observe(const Output& out) const;
  /// The result of env k's episode that ended in the last Step (nullptr if none did).
  const EpisodeResult* last_result(int k) const;

 private:
  class Pool;
  std::vector<std::unique_ptr<StepEnv>> envs_;
  std::vector<std::optional<EpisodeResult>> ended_;
  std::unique_ptr<Pool> pool_;
};

}  // namespace navbed::episode
