#include "control/scan_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <Eigen/Dense>

#include "map/distance_field.hpp"

namespace navbed::control {

std::vector<ScanTracker::Detection> ScanTracker::Detect(const ScanView& scan,
                                                       const map::OccupancyGrid& known) const {
  // The returns the known map does not explain, in beam order (-1: explained or no return).
  const std::size_t n = scan.ranges_m->size();
  std::vector<Vec2> hit(n);
  std::vector<bool> unexplained(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    const double r = (*scan.ranges_m)[k];
    if (!(r < scan.max_range_m)) continue;
    const double a = scan.pose.yaw_rad + (*scan.angles_rad)[k];
    hit[k] = scan.pose.p_m + r * Vec2(std::cos(a), std::sin(a));
    unexplained[k] = map::PointClearance(known, hit[k], config_.explained_m) >= config_.explained_m;
  }
  // Runs of neighbouring unexplained returns (a full circle's first and last beams are
  // neighbours too).
  std::vector<std::vector<Vec2>> clusters;
  std::vector<Vec2> run;
  for (std::size_t k = 0; k <= n; ++k) {
    const bool joins = k < n && unexplained[k] &&
                       (run.empty() || (hit[k] - run.back()).norm() <= config_.cluster_gap_m);
    if (!joins && !run.empty()) {
      clusters.push_back(run);
      run.clear();
    }
    if (k < n && unexplained[k]) run.push_back(hit[k]);
  }
  // (Only a scan all round: a 270-degree lidar's first and last beams are not neighbours.)
  const std::vector<double>& angles = *scan.angles_rad;
  const bool all_round = n >= 2 && angles.back() - angles.front() + (angles[1] - angles[0]) >=
                                       2.0 * 3.14159265358979323846 - 1e-9;
  if (all_round && clusters.size() >= 2 && unexplained[0] && unexplained[n - 1] &&
      (clusters.front().front() - clusters.back().back()).norm() <= config_.cluster_gap_m) {
    clusters.front().insert(clusters.front().begin(), clusters.back().begin(), clusters.back().end());
    clusters.pop_back();
  }
  std::vector<Detection> detections;
  for (const std::vector<Vec2>& c : clusters) {
    if (static_cast<int>(c.size()) < config_.min_points) continue;
    const double extent = (c.front() - c.back()).norm();
    if (extent > config_.max_extent_m) continue;
    Vec2 centroid = Vec2::Zero();
    for (const Vec2& p : c) centroid += p;
    centroid /= static_cast<double>(c.size());
    const double radius = std::clamp(0.5 * extent, config_.min_radius_m, config_.max_radius_m);
    const Vec2 away = (centroid - scan.pose.p_m).normalized();
    detections.push_back({centroid + (3.14159265358979323846 / 4.0) * radius * away, radius});
  }
  return detections;
}

void ScanTracker::Predict(Track& track, double dt_s) const {
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = f(1, 3) = dt_s;
  const double q = config_.accel_std_mps2 * config_.accel_std_mps2 * track.noise_scale;
  const double t2 = dt_s * dt_s, t3 = t2 * dt_s, t4 = t3 * dt_s;
  Eigen::Matrix4d noise = Eigen::Matrix4d::Zero();
  noise(0, 0) = noise(1, 1) = q * t4 / 4;
  noise(0, 2) = noise(2, 0) = noise(1, 3) = noise(3, 1) = q * t3 / 2;
  noise(2, 2) = noise(3, 3) = q * t2;
  track.x = f * track.x;
  track.p = f * track.p * f.transpose() + noise;
}

void ScanTracker::Correct(Track& track, const Detection& d) const {
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h(0, 0) = h(1, 1) = 1.0;
  const Eigen::Matrix2d r =
      Eigen::Matrix2d::Identity() * config_.measurement_std_m * config_.measurement_std_m;
  const Eigen::Matrix2d s = h * track.p * h.transpose() + r;
  const Eigen::Matrix<double, 4, 2> gain = track.p * h.transpose() * s.inverse();
  const Eigen::Vector2d innovation = d.centre_m - h * track.x;
  MatchNoise(track, innovation.squaredNorm(), s.trace());
  track.x += gain * innovation;
  track.p = (Eigen::Matrix4d::Identity() - gain * h) * track.p;
  track.radius_m = track.hits == 0 ? d.radius_m : 0.8 * track.radius_m + 0.2 * d.radius_m;
  ++track.hits;
  track.misses = 0;
}

void ScanTracker::MatchNoise(Track& track, double innovation_sq, double expected_sq) const {
  const double rate = config_.noise_matching_rate;
  if (rate <= 0.0) return;
  const bool first = track.hits == 0;
  track.innovation_sq =
      first ? innovation_sq : (1.0 - rate) * track.innovation_sq + rate * innovation_sq;
  track.expected_sq = first ? expected_sq : (1.0 - rate) * track.expected_sq + rate * expected_sq;
  if (track.hits < config_.noise_matching_after) return;
  track.noise_scale = std::clamp(track.noise_scale * track.innovation_sq / track.expected_sq,
                                 config_.min_noise_scale, 1.0);
}

bool ScanTracker::Standing(const Track& track) const {
  if (config_.standing_s <= 0.0 || last_t_s_ - track.born_t_s < config_.standing_s) return false;
  const Vec2 now = track.x.head<2>();
  return std::all_of(track.recent.begin(), track.recent.end(), [&](const auto& seen) {
    return (seen.second - now).norm() <= track.radius_m;
  });
}

void ScanTracker::Update(const ScanView& scan, const map::OccupancyGrid& known, double t_s) {
  const double dt = started_ ? t_s - last_t_s_ : 0.0;
  started_ = true;
  last_t_s_ = t_s;
  for (Track& track : tracks_) Predict(track, dt);
  const std::vector<Detection> detections = Detect(scan, known);
  // Greedy association, nearest pairs first (ties: track, then detection order).
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    for (std::size_t d = 0; d < detections.size(); ++d) {
      const double distance = (detections[d].centre_m - tracks_[t].x.head<2>()).norm();
      if (distance <= config_.gate_m) pairs.emplace_back(distance, t, d);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> track_taken(tracks_.size(), false), detection_taken(detections.size(), false);
  for (const auto& [distance, t, d] : pairs) {
    if (track_taken[t] || detection_taken[d]) continue;
    track_taken[t] = detection_taken[d] = true;
    Correct(tracks_[t], detections[d]);
  }
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    if (!track_taken[t]) ++tracks_[t].misses;
  }
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& track) {
                                 const bool tentative = track.hits < config_.confirm_hits;
                                 return track.misses > (tentative ? 0 : config_.max_misses);
                               }),
                tracks_.end());
  for (std::size_t d = 0; d < detections.size(); ++d) {
    if (detection_taken[d]) continue;
    Track track;
    track.id = next_id_++;
    track.born_t_s = t_s;
    track.x << detections[d].centre_m, 0.0, 0.0;
    track.p = Eigen::Vector4d(0.01, 0.01, 1.0, 1.0).asDiagonal();  // 10 cm; 1 m/s unknown
    Correct(track, detections[d]);
    tracks_.push_back(track);
  }
  for (Track& track : tracks_) {
    track.recent.emplace_back(t_s, track.x.head<2>());
    while (track.recent.front().first < t_s - config_.standing_s) track.recent.pop_front();
  }
}

std::vector<TrackedObstacle> ScanTracker::tracks() const {
  std::vector<TrackedObstacle> out;
  for (const Track& track : tracks_) {
    if (track.hits < config_.confirm_hits) continue;
    TrackedObstacle o;
    o.id = track.id;
    o.p_m = track.x.head<2>();
    o.v_mps = Standing(track) ? Vec2::Zero() : Vec2(track.x.tail<2>());
    o.radius_m = track.radius_m;
    o.position_std_m = std::sqrt(0.5 * (track.p(0, 0) + track.p(1, 1)));
    o.velocity_std_mps = std::sqrt(0.5 * (track.p(2, 2) + track.p(3, 3)));
    out.push_back(o);
  }
  return out;
}

}  // namespace navbed::control
