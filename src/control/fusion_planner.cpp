#include "control/fusion_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angles.hpp"
#include "core/check.hpp"
#include "map/distance_field.hpp"
#include "planning/planners.hpp"

namespace navbed::control {
namespace {

/// How much closer than it is now an escaping robot may come, m (see Control()).
constexpr double kEscapeSlackM = 0.005;

std::string CellText(Cell c) { return "(" + std::to_string(c.i) + ", " + std::to_string(c.j) + ")"; }

/// Calls `visit` for each cell of `grid` that the segment from `a` to `b` passes through,
/// in order, `a`'s first (Amanatides and Woo's traversal); stops early when visit returns false.
template <typename Visit>
void TraverseSegment(const map::OccupancyGrid& grid, const Vec2& a, const Vec2& b, Visit&& visit) {
  const double res = grid.resolution_m();
  const Vec2 pa = (a - grid.origin_m()) / res, pb = (b - grid.origin_m()) / res;
  int i = static_cast<int>(std::floor(pa.x())), j = static_cast<int>(std::floor(pa.y()));
  const int i_end = static_cast<int>(std::floor(pb.x())), j_end = static_cast<int>(std::floor(pb.y()));
  const Vec2 d = pb - pa;
  const int step_i = d.x() > 0 ? 1 : -1, step_j = d.y() > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double delta_i = d.x() != 0 ? std::abs(1.0 / d.x()) : kInf;
  const double delta_j = d.y() != 0 ? std::abs(1.0 / d.y()) : kInf;
  double next_i = d.x() != 0 ? ((step_i > 0 ? std::floor(pa.x()) + 1 - pa.x() : pa.x() - std::floor(pa.x())) * delta_i) : kInf;
  double next_j = d.y() != 0 ? ((step_j > 0 ? std::floor(pa.y()) + 1 - pa.y() : pa.y() - std::floor(pa.y())) * delta_j) : kInf;
  const int max_cells = std::abs(i_end - i) + std::abs(j_end - j) + 1;
  for (int n = 0; n < max_cells; ++n) {
    if (!visit(Cell{i, j})) return;
    if (next_i < next_j) {
      next_i += delta_i;
      i += step_i;
    } else {
      next_j += delta_j;
      j += step_j;
    }
  }
}

}  // namespace

FusionPlanner::FusionPlanner(const map::OccupancyGrid& known, const Vec2& goal_m, FusionConfig config)
    : known_(known),
      goal_m_(goal_m),
      config_(std::move(config)),
      dwa_(config_.dwa),
      window_(known, config_.window),
      planning_map_(known) {
  NAVBED_CHECK(config_.path_spacing_m > 0.0 && config_.lookahead_m > 0.0 && config_.max_recoveries >= 0);
  NAVBED_CHECK(config_.clearance_horizon_m + config_.dwa.rollout.radius_m <= config_.window.reach_m,
               config_.clearance_horizon_m, config_.dwa.rollout.radius_m, config_.window.reach_m);
}

void FusionPlanner::Log(double t_s, std::string kind, std::string detail) {
  events_.push_back(FusionEvent{t_s, std::move(kind), std::move(detail)});
}

std::optional<GlobalPath> PlanGlobalPath(const map::OccupancyGrid& map, const Vec2& from_m,
                                         const Vec2& goal_m, const std::string& planner,
                                         const std::vector<double>& inflation_radii_m,
                                         const planning::SmoothingConfig& smoothing,
                                         double spacing_m, const planning::PlanBudget& budget,
                                         planning::PlanStatus* status) {
  const auto start = map.CellContaining(from_m);
  const auto goal = map.CellContaining(goal_m);
  if (!start || !goal) {
    if (status) *status = start ? planning::PlanStatus::kGoalBlocked : planning::PlanStatus::kStartBlocked;
    return std::nullopt;
  }
  const map::DistanceField field(map);
  const auto search = planning::MakeGridPlanner(planner);
  planning::PlanResult result;
  for (const double radius : inflation_radii_m) {
    result = planning::PlanForDisc(*search, map, field, *start, *goal, radius, budget);
    if (result.status == planning::PlanStatus::kSuccess) break;
  }
  if (status) *status = result.status;
  if (result.status != planning::PlanStatus::kSuccess) return std::nullopt;
  const planning::SmoothPath smooth = planning::SmoothCells(map, result.cells, smoothing);
  GlobalPath path;
  path.points_m = smooth.Sample(spacing_m);
  path.key_points = planning::KeyPoints(smooth);
  // The path ends at the goal cell's centre; the goal itself may lie elsewhere in that cell.
  const double to_goal = path.points_m.empty() ? 0.0 : (path.points_m.back() - goal_m).norm();
  if (path.points_m.empty() || to_goal > 1e-9) path.points_m.push_back(goal_m);
  if (path.key_points.empty()) {
    path.key_points.push_back({goal_m, 0.0});
  } else {
    path.key_points.back() = planning::KeyPoint{goal_m, path.key_points.back().s_m + to_goal};
  }
  for (const Vec2& p : path.points_m) {
    const auto cell = map.CellContaining(p);
    if (cell && (path.cells.empty() || path.cells.back() != *cell)) path.cells.push_back(*cell);
  }
  return path;
}

std::vector<double> FusionPlanner::InflationRadii() const {
  // At least the DWA's footprint: a passage the planner takes must be one the DWA accepts.
  const double footprint = std::max(config_.robot_radius_m, config_.dwa.rollout.radius_m);
  if (config_.preferred_inflation_m > footprint) return {config_.preferred_inflation_m, footprint};
  return {footprint};
}

bool FusionPlanner::Plan(const Pose2& pose) {
  if (config_.global_planner == "none") {
    path_m_ = {goal_m_};
    key_points_ = {planning::KeyPoint{goal_m_, 0.0}};
    if (const auto cell = known_.CellContaining(goal_m_)) first_path_cells_ = {*cell};
  } else {
    std::optional<GlobalPath> path =
        PlanGlobalPath(planning_map_, pose.p_m, goal_m_, config_.global_planner, InflationRadii(),
                       config_.smoothing, config_.path_spacing_m, config_.plan_budget,
                       &last_plan_status_);
    if (!path) return false;
    path_m_ = std::move(path->points_m);
    key_points_ = std::move(path->key_points);
    if (first_path_cells_.empty()) first_path_cells_ = std::move(path->cells);
  }
  closest_ = 0;
  next_key_ = 0;
  rebaseline_ = true;  // a new path is not progress
  return true;
}

bool FusionPlanner::Start(const Pose2& pose, double t_s) {
  last_progress_s_ = t_s;
  guide_m_ = goal_m_;
  if (!Plan(pose)) {
    Log(t_s, "no_path", last_plan_status_ == planning::PlanStatus::kBudgetExhausted
                            ? "the planning budget ran out before a path from the start was found"
                            : "no path from the start to the goal on the known map");
    return false;
  }
  Log(t_s, "plan", config_.global_planner + ": " + std::to_string(path_m_.size()) + " points, " +
                       std::to_string(key_points_.size()) + " key points");
  return true;
}

double FusionPlanner::remaining_m() const {
  if (path_m_.empty()) return 0.0;
  return config_.path_spacing_m * static_cast<double>(path_m_.size() - 1 - std::min(closest_, path_m_.size() - 1));
}

void FusionPlanner::OnScan(const ScanView& scan, double t_s) {
  window_.Update(scan);
  if (config_.global_planner == "none") return;
  // Clear every cell a beam passes through before its return (or to its maximum range), then
  // mark the returns: what the lidar sees now wins over what it saw before.
  for (std::size_t b = 0; b < scan.ranges_m->size(); ++b) {
    const double range = std::min((*scan.ranges_m)[b], scan.max_range_m);
    const Vec2 end = scan.pose.p_m + range * window_.beam_directions()[b];
    const auto end_cell = known_.CellContaining(end);
    const bool hit = (*scan.ranges_m)[b] < scan.max_range_m;
    TraverseSegment(known_, scan.pose.p_m, end, [&](Cell c) {
      if (hit && end_cell && c == *end_cell) return false;  // the cell of the return stays
      if (!known_.InBounds(c) || known_.IsBlocked(c)) return false;  // a known wall ends the beam
      if (planning_map_.IsBlocked(c)) planning_map_.SetBlocked(c, false);
      return true;
    });
  }
  std::vector<Cell> fresh;
  for (const Cell& c : window_.unknown_cells()) {
    if (planning_map_.IsBlocked(c)) continue;
    planning_map_.SetBlocked(c, true);
    fresh.push_back(c);
  }
  // Replan when a newly sensed cell lies on the path ahead.
  const double near = config_.dwa.rollout.radius_m + 0.5 * known_.resolution_m();
  for (const Cell& c : fresh) {
    const Vec2 centre = known_.CellCenter(c);
    bool on_path = false;
    for (std::size_t k = closest_; k < path_m_.size() && !on_path; ++k) {
      on_path = known_.CellContaining(path_m_[k]) == c || (path_m_[k] - centre).norm() < near;
    }
    if (!on_path) continue;
    if (Plan(scan.pose)) {
      ++replans_;
      Log(t_s, "replan", "sensed cell " + CellText(c) + " on the path");
    } else {
      Log(t_s, "replan", "sensed cell " + CellText(c) + " on the path; " +
                             (last_plan_status_ == planning::PlanStatus::kBudgetExhausted
                                  ? "the planning budget ran out"
                                  : "no other path") +
                             ", keeping it");
    }
    break;
  }
}

bool Oscillating(const std::deque<CommandSample>& history, double now_s, const Vec2& p_m,
                 double window_s, int flips, double radius_m) {
  if (history.empty() || now_s - history.front().t_s < 0.9 * window_s) return false;
  int count = 0;
  double last_sign = 0.0;
  double spread = 0.0;
  for (const CommandSample& s : history) {
    spread = std::max(spread, (s.p_m - p_m).norm());
    if (std::abs(s.w_radps) < 0.1) continue;
    const double sign = s.w_radps > 0 ? 1.0 : -1.0;
    if (last_sign != 0.0 && sign != last_sign) ++count;
    last_sign = sign;
  }
  return count >= flips && spread < radius_m;
}

void FusionPlanner::StartRecovery(const Pose2& pose, double t_s, const std::string& reason) {
  ++recoveries_;
  ++recoveries_in_a_row_;
  history_.clear();
  last_progress_s_ = t_s;  // give the recovery time to work
  if (recoveries_in_a_row_ > config_.max_recoveries) {
    stuck_ = true;
    Log(t_s, "stuck", std::to_string(config_.max_recoveries) + " recoveries in a row without progress");
    return;
  }
  // Cycle through the behaviours, cheapest first.
  const int behaviour = (recoveries_in_a_row_ - 1) % 3;
  if (behaviour == 0) {
    // Forget what was sensed before this scan (a body that moved away, say), then replan.
    planning_map_ = known_;
    for (const Cell& c : window_.unknown_cells()) planning_map_.SetBlocked(c, true);
    const bool planned = config_.global_planner != "none" && Plan(pose);
    if (planned) ++replans_;
    Log(t_s, "recovery", reason + ": cleared the sensed cells and " + (planned ? "replanned" : "kept the path"));
  } else {
    mode_ = behaviour == 1 ? Mode::kRotate : Mode::kBackOff;
    mode_started_s_ = t_s;
    mode_start_p_m_ = pose.p_m;
    // The way out: up the clearance (central differences over one window cell), else back.
    const double h = window_.resolution_m();
    const Vec2 slope(window_.Clearance(pose.p_m + Vec2(h, 0)) - window_.Clearance(pose.p_m - Vec2(h, 0)),
                     window_.Clearance(pose.p_m + Vec2(0, h)) - window_.Clearance(pose.p_m - Vec2(0, h)));
    away_heading_rad_ = slope.norm() > 1e-9 ? std::atan2(slope.y(), slope.x()) : pose.yaw_rad + kPi;
    away_aligned_ = false;
    Log(t_s, "recovery", reason + (behaviour == 1 ? ": rotating towards the guide" : ": moving away from the nearest obstacle"));
  }
}

Twist2 FusionPlanner::Control(const Pose2& pose, const Twist2& twist, double t_s) {
  last_dwa_ = DwaResult{};
  if (stuck_ || path_m_.empty()) return Twist2{0.0, 0.0};
  const auto clearance = [this](const Vec2& p) { return window_.Clearance(p); };
  // Where the robot is along the path: the closest sample, searched forwards.
  for (std::size_t k = closest_; k < path_m_.size() && k < closest_ + 200; ++k) {
    if ((path_m_[k] - pose.p_m).norm() < (path_m_[closest_] - pose.p_m).norm()) closest_ = k;
  }
  const double s_here = config_.path_spacing_m * static_cast<double>(closest_);
  const double remaining = remaining_m() + (path_m_[closest_] - pose.p_m).norm();
  if (rebaseline_) {
    best_remaining_m_ = remaining;
    rebaseline_ = false;
  } else if (remaining < best_remaining_m_ - config_.progress_step_m) {
    best_remaining_m_ = remaining;
    last_progress_s_ = t_s;
    recoveries_in_a_row_ = 0;
  }
  // The next key point, and the guide.
  while (next_key_ + 1 < key_points_.size() &&
         ((key_points_[next_key_].p_m - pose.p_m).norm() < config_.key_point_radius_m ||
          s_here >= key_points_[next_key_].s_m)) {
    Log(t_s, "key_point", "reached key point " + std::to_string(next_key_));
    ++next_key_;
  }
  const planning::KeyPoint& key = key_points_[next_key_];
  if (key.s_m <= s_here + config_.lookahead_m || path_m_.size() == 1) {
    guide_m_ = key.p_m;
  } else {
    const auto ahead = static_cast<std::size_t>(std::lround((s_here + config_.lookahead_m) / config_.path_spacing_m));
    guide_m_ = path_m_[std::min(ahead, path_m_.size() - 1)];
  }

  if (mode_ == Mode::kRotate) {
    const Vec2 to_guide = guide_m_ - pose.p_m;
    const double error = AngleDifference(std::atan2(to_guide.y(), to_guide.x()), pose.yaw_rad);
    if (std::abs(error) > 0.2 && t_s - mode_started_s_ < config_.rotate_max_s) {
      return Twist2{0.0, std::copysign(0.5 * config_.dwa.limits.max_yaw_rate_radps, error)};
    }
    mode_ = Mode::kTrack;
  } else if (mode_ == Mode::kBackOff) {
    // Away from the nearest obstacle: turn until the heading or its reverse (whichever is
    // nearer) points down the clearance's slope, then drive that way. The footprint here is
    // the robot's own radius: a robot pinned inside the margin must still be able to leave.
    const Vec2 away(std::cos(away_heading_rad_), std::sin(away_heading_rad_));
    const Vec2 facing(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad));
    const double sign = away.dot(facing) >= 0.0 ? 1.0 : -1.0;
    const double error = AngleDifference(std::atan2(sign * away.y(), sign * away.x()), pose.yaw_rad);
    if (!away_aligned_ && std::abs(error) > 0.3 && t_s - mode_started_s_ < config_.rotate_max_s) {
      return Twist2{0.0, std::copysign(0.5 * config_.dwa.limits.max_yaw_rate_radps, error)};
    }
    if (!away_aligned_) {
      away_aligned_ = true;
      mode_start_p_m_ = pose.p_m;
      away_sign_ = sign;
    }
    const double moved = (pose.p_m - mode_start_p_m_).norm();
    const Twist2 drive{away_sign_ * config_.back_off_speed_mps, 0.0};
    const Rollout ahead = Simulate(pose, drive, RolloutConfig{0.5, 0.05, config_.robot_radius_m + 0.01}, clearance);
    const bool clear = std::isinf(ahead.distance_to_collision_m);
    const double max_s = config_.rotate_max_s + config_.back_off_m / config_.back_off_speed_mps + 1.0;
    if (moved < config_.back_off_m && clear && t_s - mode_started_s_ < max_s) return drive;
    mode_ = Mode::kTrack;
  }
  if (t_s - last_progress_s_ > config_.progress_timeout_s) {
    StartRecovery(pose, t_s, "no progress for " + std::to_string(static_cast<int>(config_.progress_timeout_s)) + " s");
    if (stuck_ || mode_ != Mode::kTrack) return Twist2{0.0, 0.0};
  } else if (Oscillating(history_, t_s, pose.p_m, config_.oscillation_window_s,
                         config_.oscillation_flips, config_.oscillation_radius_m)) {
    StartRecovery(pose, t_s, "oscillation");
    if (stuck_ || mode_ != Mode::kTrack) return Twist2{0.0, 0.0};
  }

  CriticContext context;
  context.pose = pose;
  context.guide_point_m = guide_m_;
  if (path_m_.size() > 1) {
    const std::size_t span = static_cast<std::size_t>(std::ceil(config_.lookahead_m / config_.path_spacing_m)) + 20;
    // Every second sample: chords of 2 x 0.1 m stay within a centimetre of arcs of radius
    // 0.5 m, and the path critic costs half as much.
    const std::size_t end = std::min(path_m_.size(), closest_ + span);
    for (std::size_t k = closest_; k < end; k += 2) context.path_m.push_back(path_m_[k]);
    if ((end - 1 - closest_) % 2 != 0) context.path_m.push_back(path_m_[end - 1]);
  }
  context.max_speed_mps = config_.dwa.limits.max_speed_mps;
  context.clearance_horizon_m = config_.clearance_horizon_m;
  last_dwa_ = dwa_.Plan(pose, twist, context, clearance);
  // Escape: a robot at rest inside the DWA's footprint margin (pushed, sensed late, or where
  // the clearance's lower bound reads up to half a window-cell diagonal short) finds every
  // move "in collision" (at most turning on the spot is left) and would stay frozen. Then,
  // and only then, the footprint shrinks for this cycle to what the robot has now (never
  // below the robot itself), so that any move that gets no closer is allowed.
  const auto can_drive = [](const DwaResult& r) {
    for (std::size_t k = 0; k < r.candidates.size(); ++k) {
      if (std::isfinite(r.totals[k]) && r.candidates[k].command.v_mps != 0.0) return true;
    }
    return false;
  };
  if (!can_drive(last_dwa_) && std::abs(twist.v_mps) < 0.05) {
    const double blur = 0.5 * std::sqrt(2.0) * window_.resolution_m();
    const double footprint = std::clamp(window_.Clearance(pose.p_m) - blur - kEscapeSlackM,
                                        config_.robot_radius_m, config_.dwa.rollout.radius_m);
    if (footprint < config_.dwa.rollout.radius_m) {
      DwaResult escape = dwa_.Plan(pose, twist, context, clearance, footprint);
      if (can_drive(escape)) {
        last_dwa_ = std::move(escape);
        ++escapes_;
      }
    }
  }
  if (!last_dwa_.stoppable) ++non_stoppable_cycles_;
  history_.push_back(CommandSample{t_s, pose.p_m, last_dwa_.command.w_radps});
  while (!history_.empty() && t_s - history_.front().t_s > config_.oscillation_window_s) history_.pop_front();
  return last_dwa_.command;
}

}  // namespace navbed::control
