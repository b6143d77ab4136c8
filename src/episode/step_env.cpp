#include "episode/step_env.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "control/rolling_window.hpp"
#include "core/check.hpp"
#include "core/error.hpp"
#include "core/text.hpp"

namespace navbed::episode {

namespace {

/// An InputError naming `where` and `field` unless both parts of the action are finite.
void RequireFinite(double a0, double a1, const char* where, const std::string& field) {
  if (std::isfinite(a0) && std::isfinite(a1)) return;
  throw InputError(Problem{SourceLocation{where, 0, 0}, field,
                           "(" + FormatNumber(a0) + ", " + FormatNumber(a1) + ")",
                           "must be finite"});
}

}  // namespace

StepEnv::StepEnv(std::shared_ptr<const scenario::LoadedScenario> loaded, StepEnvConfig config)
    : loaded_(std::move(loaded)), config_(config) {
  NAVBED_CHECK(loaded_ != nullptr);
  NAVBED_CHECK(config_.window_cells >= 0 && config_.max_tracks >= 0);
}

void StepEnv::Reset(std::uint64_t seed) {
  seed_ = seed;
  episode_.reset();  // one world at a time
  EpisodeOptions options;
  options.drawable = true;
  episode_ = std::make_unique<Episode>(*loaded_, seed, std::move(options));
}

int StepEnv::beams() const { return loaded_->scenario.lidar.beams; }
double StepEnv::max_range_m() const { return loaded_->scenario.lidar.range_m; }

std::array<double, 2> StepEnv::action_high() const {
  const scenario::Scenario& s = loaded_->scenario;
  if (config_.action == ActionKind::kTwist) return {s.robot.max_speed_mps, s.robot.max_yaw_rate_radps};
  const double wheel = s.motors.max_wheel_speed_radps.value_or(s.robot.max_speed_mps /
                                                               s.robot.wheel_radius_m);
  return {wheel, wheel};
}

std::array<double, 2> StepEnv::action_low() const {
  const auto high = action_high();
  return {-high[0], -high[1]};
}

Twist2 StepEnv::TwistOfAction(double a0, double a1) const {
  RequireFinite(a0, a1, "action", "");
  const auto lo = action_low(), hi = action_high();
  a0 = std::clamp(a0, lo[0], hi[0]);
  a1 = std::clamp(a1, lo[1], hi[1]);
  if (config_.action == ActionKind::kTwist) return Twist2{a0, a1};
  const scenario::RobotConfig& r = loaded_->scenario.robot;
  return sim::TwistFromWheels(sim::DiffDriveGeometry{r.wheel_radius_m, r.wheel_base_m}, a0, a1);
}

StepStatus StepEnv::Step(double a0, double a1) {
  NAVBED_CHECK(running());
  const Twist2 command = TwistOfAction(a0, a1);
  if (episode_->Advance(command)) return {};
  const Outcome outcome = episode_->Finish().outcome;
  return outcome == Outcome::kTimeout ? StepStatus{false, true} : StepStatus{true, false};
}

std::array<double, 2> StepEnv::ExpertAction() {
  const Twist2 t = episode_->PlannerCommand();
  if (config_.action == ActionKind::kTwist) return {t.v_mps, t.w_radps};
  const scenario::RobotConfig& r = loaded_->scenario.robot;
  const auto [left, right] =
      sim::WheelsFromTwist(sim::DiffDriveGeometry{r.wheel_radius_m, r.wheel_base_m}, t);
  return {left, right};
}

double StepEnv::distance_to_goal_m() const {
  return (episode_->goal_m() - episode_->robot_pose().p_m).norm();
}

void StepEnv::Observe(float* scan, float* goal, float* twist, std::uint8_t* window,
                      float* tracks) const {
  ObserveEpisode(*episode_, config_.window_cells, scan, goal, twist, window, config_.max_tracks,
                 tracks);
}

namespace {

/// The planner's tracks as rows of kTrackFields (see step_env.hpp), nearest first.
void ObserveTracks(const Episode& episode, const Pose2& pose, int max_tracks, float* rows) {
  std::fill(rows, rows + static_cast<std::size_t>(max_tracks) * kTrackFields, 0.0f);
  std::vector<TrackedObstacle> tracks = episode.planner().TracksNow(episode.time_s());
  std::stable_sort(tracks.begin(), tracks.end(), [&](const auto& a, const auto& b) {
    return (a.p_m - pose.p_m).squaredNorm() < (b.p_m - pose.p_m).squaredNorm();
  });
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  const auto frame = [&](const Vec2& d) {
    return Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  };
  for (int k = 0; k < max_tracks && k < static_cast<int>(tracks.size()); ++k) {
    const Vec2 p = frame(tracks[k].p_m - pose.p_m), v = frame(tracks[k].v_mps);
    float* row = rows + static_cast<std::size_t>(k) * kTrackFields;
    const double fields[kTrackFields] = {1.0, p.x(), p.y(), v.x(), v.y(), tracks[k].radius_m};
    for (int f = 0; f < kTrackFields; ++f) row[f] = static_cast<float>(fields[f]);
  }
}

}  // namespace

void ObserveEpisode(const Episode& episode, int window_cells, float* scan, float* goal,
                    float* twist, std::uint8_t* window, int max_tracks, float* tracks) {
  const Pose2 pose = episode.robot_pose();
  const sim::LidarScan* last = episode.last_scan();
  const int n = episode.scenario().scenario.lidar.beams;
  const double max_range_m = episode.scenario().scenario.lidar.range_m;
  for (int b = 0; b < n; ++b) {
    scan[b] = static_cast<float>(
        last && b < static_cast<int>(last->ranges_m.size()) ? last->ranges_m[b] : max_range_m);
  }
  const Vec2 d = episode.goal_m() - pose.p_m;
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  goal[0] = static_cast<float>(c * d.x() + s * d.y());
  goal[1] = static_cast<float>(-s * d.x() + c * d.y());
  const Twist2 v = episode.robot_twist();
  twist[0] = static_cast<float>(v.v_mps);
  twist[1] = static_cast<float>(v.w_radps);
  if (max_tracks > 0 && tracks != nullptr) ObserveTracks(episode, pose, max_tracks, tracks);
  if (window_cells == 0 || window == nullptr) return;
  const map::OccupancyGrid& grid = episode.planner().window().grid();
  const int side = window_cells;
  const double res =
      grid.cell_count() > 0 ? grid.resolution_m() : episode.scenario().grid.resolution_m();
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j) {
      const Vec2 p = pose.p_m + res * Vec2(j - 0.5 * side + 0.5, 0.5 * side - i - 0.5);
      const auto cell = grid.CellContaining(p);
      window[i * side + j] = !cell || grid.IsBlocked(*cell) ? 255 : 0;
    }
  }
}

/// Runs job(k) for k in [0, n) on `threads` threads: the caller's and threads - 1 workers,
/// thread t always taking k = t, t + threads, ...: an env stays on its thread, its memory in
/// that core's caches and its allocator's arena (handing envs to whichever thread is free
/// measured 15-20 % slower on two threads, though it evens out uneven steps). Which thread
/// runs which env changes nothing in it. Workers spin a little before they sleep, so that a
/// loop of short steps does not pay a wake-up every step.
class VectorStepEnv::Pool {
 public:
  explicit Pool(int threads) {
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { Work(t); });
  }
  ~Pool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
      ++generation_;
    }
    wake_.notify_all();
    for (std::thread& w : workers_) w.join();
  }

  void Run(int n, const std::function<void(int)>& job) {
    job_ = &job;
    n_ = n;
    error_ = nullptr;
    pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      generation_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
    Share(0);
    while (pending_.load(std::memory_order_acquire) > 0) std::this_thread::yield();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void Share(int t) {
    try {
      for (int k = t; k < n_; k += static_cast<int>(workers_.size()) + 1) (*job_)(k);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }

  void Work(int t) {
    std::uint64_t seen = 0;
    for (;;) {
      // Spin for about 0.2 ms, then sleep until the next generation.
      const auto spin_until = std::chrono::steady_clock::now() + std::chrono::microseconds(200);
      while (generation_.load(std::memory_order_acquire) == seen &&
             std::chrono::steady_clock::now() < spin_until) {
      }
      if (generation_.load(std::memory_order_acquire) == seen) {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return generation_.load() != seen; });
      }
      seen = generation_.load(std::memory_order_acquire);
      if (quit_) return;
      Share(t);
      pending_.fetch_sub(1, std::memory_order_acq_rel);
    }
  }

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  const std::function<void(int)>* job_ = nullptr;
  int n_ = 0;
  bool quit_ = false;
  std::exception_ptr error_;
};

VectorStepEnv::VectorStepEnv(std::shared_ptr<const scenario::LoadedScenario> loaded,
                             StepEnvConfig config, int n, int threads) {
  NAVBED_CHECK(n >= 1);
  for (int k = 0; k < n; ++k) envs_.push_back(std::make_unique<StepEnv>(loaded, config));
  ended_.resize(n);
  pool_ = std::make_unique<Pool>(std::clamp(threads, 1, n));
}

VectorStepEnv::~VectorStepEnv() = default;

void VectorStepEnv::Reset(const std::vector<std::uint64_t>& seeds) {
  NAVBED_CHECK(static_cast<int>(seeds.size()) == size());
  for (auto& e : ended_) e.reset();
  pool_->Run(size(), [&](int k) { envs_[k]->Reset(seeds[k]); });
}

namespace {

/// Row k of the observation buffers.
void ObserveRow(const StepEnv& env, int k, float* scan, float* goal, float* twist,
                std::uint8_t* window, float* tracks, double* distance_m) {
  const int beams = env.beams(), cells = env.config().window_cells;
  const std::size_t track_floats = static_cast<std::size_t>(env.config().max_tracks) * kTrackFields;
  env.Observe(scan + static_cast<std::size_t>(k) * beams, goal + 2 * k, twist + 2 * k,
              window ? window + static_cast<std::size_t>(k) * cells * cells : nullptr,
              tracks ? tracks + k * track_floats : nullptr);
  if (distance_m) distance_m[k] = env.distance_to_goal_m();
}

}  // namespace

void VectorStepEnv::Step(const double* actions, const std::vector<std::uint64_t>& next_seeds,
                         std::vector<StepStatus>& status, const Output& out) {
  NAVBED_CHECK(static_cast<int>(next_seeds.size()) == size());
  for (int k = 0; k < size(); ++k) {
    RequireFinite(actions[2 * k], actions[2 * k + 1], "actions", "row " + std::to_string(k));
  }
  status.assign(size(), StepStatus{});
  pool_->Run(size(), [&](int k) {
    StepEnv& env = *envs_[k];
    ended_[k].reset();
    // An episode that ended at its reset (no path from the start, a void first scan) ends
    // now, as a terminated step.
    status[k] =
        env.running() ? env.Step(actions[2 * k], actions[2 * k + 1]) : StepStatus{true, false};
    if (status[k].terminated || status[k].truncated) {
      if (out.final_scan) {
        ObserveRow(env, k, out.final_scan, out.final_goal, out.final_twist, out.final_window,
                   out.final_tracks, out.final_distance_m);
      }
      ended_[k] = env.episode().TakeResult();
      env.Reset(next_seeds[k]);
    }
    ObserveRow(env, k, out.scan, out.goal, out.twist, out.window, out.tracks, out.distance_m);
  });
}

void VectorStepEnv::Observe(const Output& out) const {
  for (int k = 0; k < size(); ++k) {
    ObserveRow(*envs_[k], k, out.scan, out.goal, out.twist, out.window, out.tracks, out.distance_m);
  }
}

const EpisodeResult* VectorStepEnv::last_result(int k) const {
  return ended_[k] ? &*ended_[k] : nullptr;
}

}  // namespace navbed::episode
