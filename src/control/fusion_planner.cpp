#include "control/fusion_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/angles.hpp"
#include "core/check.hpp"
#include "core/shared_cache.hpp"
#include "core/text.hpp"
#include "map/block_grid.hpp"
#include "map/distance_field.hpp"
#include "map/grid_traversal.hpp"
#include "planning/planners.hpp"

namespace navbed::control {
namespace {

/// How much closer than it is now an escaping robot may come, m (see Control()).
constexpr double kEscapeSlackM = 0.005;
/// Two replanning recoveries this close together are at the same place, m (StartRecovery).
constexpr double kSamePlaceM = 0.5;
/// The stretch of path given up there, m (AvoidAhead).
constexpr double kAvoidLengthM = 0.3;

/// The recovery motions' settings from the fusion planner's.
RecoveryConfig RecoveryConfigFor(const FusionConfig& config) {
  RecoveryConfig recovery{config.rotate_max_s,         config.back_off_m,
                          config.back_off_speed_mps,   0.5 * config.local.limits.max_yaw_rate_radps,
                          config.local.robot_radius_m, config.local.rollout.polygon};
  recovery.margin_radius_m = config.local.rollout.radius_m;
  recovery.period_s = config.local.period_s;
  return recovery;
}

/// The window's configuration with a reach that covers what `local` reads.
RollingWindowConfig WindowFor(RollingWindowConfig window, const LocalPlanner* local,
                              double footprint_m) {
  NAVBED_CHECK(local != nullptr);
  window.reach_m =
      std::max(window.reach_m, WindowReachFor(local->clearance_reach_m(), footprint_m));
  return window;
}

std::string CellText(Cell c) { return "(" + std::to_string(c.i) + ", " + std::to_string(c.j) + ")"; }

/// The index of the first of the ascending `angles` not below `angle` (std::lower_bound's),
/// searched from where evenly spaced angles (`spacing` apart) would have it: a step or two
/// for a lidar's beams, a walk for uneven ones.
std::size_t FirstAtLeast(const std::vector<double>& angles, double angle, double spacing) {
  const double guess = spacing > 0.0 ? (angle - angles.front()) / spacing : 0.0;
  std::size_t k = !(guess > 0.0)                                ? 0  // (NaN too)
                  : guess >= static_cast<double>(angles.size()) ? angles.size()
                                                                : static_cast<std::size_t>(guess);
  while (k < angles.size() && angles[k] < angle) ++k;
  while (k > 0 && angles[k - 1] >= angle) --k;
  return k;
}

}  // namespace

FusionPlanner::FusionPlanner(const map::OccupancyGrid& known, const Vec2& goal_m,
                             FusionConfig config)
    : FusionPlanner(known, goal_m, config, MakeLocalPlanner(config.local_planner, config.local)) {}

FusionPlanner::FusionPlanner(const map::OccupancyGrid& known, const Vec2& goal_m,
                             FusionConfig config, std::unique_ptr<LocalPlanner> local)
    : known_(known),
      goal_m_(goal_m),
      config_(std::move(config)),
      local_(std::move(local)),
      window_(known, WindowFor(config_.window, local_.get(), config_.local.rollout.radius_m)),
      planning_map_(known),
      inflation_(known, inflation_radii_m()),
      tracker_(config_.tracking),
      scan_tracker_(config_.scan_tracker),
      progress_(config_.progress_step_m, config_.progress_timeout_s),
      oscillation_(config_.oscillation_window_s, config_.oscillation_flips,
                   config_.oscillation_radius_m),
      rest_(config_.rest_timeout_s),
      recovery_(RecoveryConfigFor(config_)) {
  NAVBED_CHECK(config_.tracking.spacing_m > 0.0 && config_.tracking.lookahead_m > 0.0 &&
               config_.max_recoveries >= 0);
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
  std::optional<map::DistanceField> field;  // computed when a search needs it
  const auto inflated = [&](double radius_m) {
    if (!field) field.emplace(map);
    return map::Inflate(map, *field, radius_m);
  };
  return PlanGlobalPath(map, inflated, from_m, goal_m, planner, inflation_radii_m, smoothing,
                        spacing_m, budget, status);
}

std::optional<GlobalPath> PlanGlobalPath(const map::OccupancyGrid& map, const InflatedMap& inflated,
                                         const Vec2& from_m, const Vec2& goal_m,
                                         const std::string& planner,
                                         const std::vector<double>& inflation_radii_m,
                                         const planning::SmoothingConfig& smoothing,
                                         double spacing_m, const planning::PlanBudget& budget,
                                         planning::PlanStatus* status, double band_radius_m) {
  const auto start = map.CellContaining(from_m);
  const auto goal = map.CellContaining(goal_m);
  if (!start || !goal) {
    if (status) *status = start ? planning::PlanStatus::kGoalBlocked : planning::PlanStatus::kStartBlocked;
    return std::nullopt;
  }
  const auto search = planning::MakeGridPlanner(planner);
  planning::PlanResult result;
  double used_m = 0.0;
  for (const double radius : inflation_radii_m) {
    result = radius < band_radius_m
                 ? planning::PlanAcrossBand(map, inflated(radius), inflated(band_radius_m), *start,
                                            *goal, kTightBandCost, budget)
                 : planning::PlanOnInflated(*search, map, inflated(radius), *start, *goal, budget);
    used_m = radius;
    if (result.status == planning::PlanStatus::kSuccess) break;
  }
  if (status) *status = result.status;
  if (result.status != planning::PlanStatus::kSuccess) return std::nullopt;
  // A tight passage's path is smoothed keeping the band's radius, not the safety distance: its
  // shortcuts may reach the band (where it crosses straight) but not cut into it.
  planning::SmoothingConfig smoothing_used = smoothing;
  if (used_m < band_radius_m)
    smoothing_used.safety_distance_m = std::min(smoothing.safety_distance_m, band_radius_m);
  const planning::SmoothPath smooth = planning::SmoothCells(map, result.cells, smoothing_used);
  GlobalPath path;
  path.inflation_m = used_m;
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

double FusionPlanner::footprint_inflation_m() const {
  // At least the local planner's footprint: a passage the planner takes must be one it accepts.
  return config_.passage_radius_m > 0.0
             ? config_.passage_radius_m
             : std::max(config_.local.robot_radius_m, config_.local.rollout.radius_m);
}

std::vector<double> FusionPlanner::inflation_radii_m() const {
  const double footprint = footprint_inflation_m();
  std::vector<double> radii;
  if (config_.preferred_inflation_m > footprint) radii.push_back(config_.preferred_inflation_m);
  radii.push_back(footprint);
  // A tight passage: the footprint less its margin, plus the tight margin.
  const double margin = config_.local.rollout.radius_m - config_.local.robot_radius_m;
  const double tight = footprint - margin + config_.tight_margin_m;
  if (config_.tight_margin_m > 0.0 && tight < footprint) radii.push_back(tight);
  return radii;
}

std::vector<double> FusionPlanner::ReplanRadii() const {
  std::vector<double> radii = inflation_radii_m();
  // Among tracked movers a tight gap is most likely one between people, who move: no passage.
  // (With it, the dense lobby lost 2 of 50 arrivals, the robot creeping between walkers.)
  if (!tracks_.empty() && radii.back() < footprint_inflation_m()) radii.pop_back();
  return radii;
}

void FusionPlanner::MarkTightCells(const GlobalPath& path) {
  tight_cells_.clear();
  const double footprint = footprint_inflation_m();
  if (path.inflation_m >= footprint) return;
  const map::OccupancyGrid keeps = inflation_.Inflated(sensed_blocked_, footprint);
  for (const Cell& c : path.cells) {
    if (keeps.IsBlocked(c)) tight_cells_.push_back(c);
  }
}

bool FusionPlanner::InTightPassage(const Pose2& pose) const {
  if (tight_cells_.empty()) return false;
  for (const Vec2& p : tracker_.PathAhead()) {
    if ((p - pose.p_m).norm() > config_.tight_reach_m) return false;
    const auto cell = planning_map_.CellContaining(p);
    if (cell && std::find(tight_cells_.begin(), tight_cells_.end(), *cell) != tight_cells_.end())
      return true;
  }
  return false;
}

Vec2 FusionPlanner::GuideFrom(const Pose2& pose, bool in_tight_passage, double ahead_m) const {
  // Near a tight passage the line test would hide the way through (the window's clearance
  // bound is up to a cell short on a gap's ridge, more than the passage spares): the guide
  // stands.
  if (!config_.guide_in_sight || in_tight_passage) return tracker_.guide_point_m();
  // The robot's radius (a polygon's: what it is planned for), or what the path keeps where that
  // is less (a tight passage's).
  const double radius =
      std::min({config_.local.robot_radius_m, footprint_inflation_m(), path_inflation_m_});
  // Sphere tracing along the line on the window's clearance (a lower bound, so a leap of
  // clearance - radius never passes over an obstacle), at least 2 cm a step: a line that
  // grazes the radius by less than a centimetre may count as clear. The guide steers; it does
  // not keep the robot off anything (the local planner does).
  constexpr double kMinLeapM = 0.02;
  const auto in_sight = [&](const Vec2& from, const Vec2& to) {
    const double length = (to - from).norm();
    const Vec2 along = length > 0.0 ? Vec2((to - from) / length) : Vec2::Zero();
    for (double s = 0.0;;) {
      const double clearance = window_.Clearance(from + std::min(s, length) * along);
      if (clearance < radius) return false;
      if (s >= length) return true;
      s += std::max(clearance - radius, kMinLeapM);
    }
  };
  // The path keeps within the robot's own radius of the line to the guide: heading straight for
  // it keeps the robot over the path.
  return tracker_.GuideInSight(pose.p_m, in_sight, ahead_m, config_.local.robot_radius_m);
}

std::optional<GlobalPath> FusionPlanner::FirstPlan(const Vec2& from_m) {
  // The map before any sensing: its field is the one the world and the metrics ask for too.
  const auto inflated = [this](double radius_m) {
    return map::Inflate(planning_map_, *map::SharedDistanceField(planning_map_), radius_m);
  };
  const auto plan = [&](planning::PlanStatus* status) {
    return PlanGlobalPath(planning_map_, inflated, from_m, goal_m_, config_.global_planner,
                          inflation_radii_m(), config_.smoothing, config_.tracking.spacing_m,
                          config_.plan_budget, status, footprint_inflation_m());
  };
  // A time budget makes the plan depend on the machine: such plans are not shared.
  if (config_.plan_budget.max_time_s > 0.0) return plan(&last_plan_status_);
  struct Key {
    map::OccupancyGrid map;
    Vec2 from_m, goal_m;
    std::string planner;
    std::vector<double> radii_m;
    planning::SmoothingConfig smoothing;
    double spacing_m;
    std::int64_t max_expansions;
    bool operator==(const Key& o) const {
      return from_m == o.from_m && goal_m == o.goal_m && planner == o.planner &&
             radii_m == o.radii_m && smoothing == o.smoothing && spacing_m == o.spacing_m &&
             max_expansions == o.max_expansions && map == o.map;
    }
  };
  struct Planned {
    std::optional<GlobalPath> path;
    planning::PlanStatus status;
    std::size_t bytes;
  };
  // The last 8 first plans, up to 64 MiB of maps.
  static SharedCache<Key, Planned> cache(8, std::size_t{64} << 20,
                                         [](const Planned& p) { return p.bytes; });
  const auto planned = cache.Get(
      Key{planning_map_, from_m, goal_m_, config_.global_planner, inflation_radii_m(),
          config_.smoothing, config_.tracking.spacing_m, config_.plan_budget.max_expansions},
      [&] {
        Planned p;
        p.status = planning::PlanStatus::kSuccess;
        p.path = plan(&p.status);
        p.bytes = planning_map_.cell_count() + (p.path ? p.path->points_m.size() * sizeof(Vec2) +
                                                             p.path->cells.size() * sizeof(Cell)
                                                       : 0);
        return p;
      });
  last_plan_status_ = planned->status;
  return planned->path;
}

bool FusionPlanner::Plan(const Pose2& pose) {
  if (config_.global_planner == "none") {
    tracker_.SetPath({goal_m_}, {planning::KeyPoint{goal_m_, 0.0}});
    if (const auto cell = known_.CellContaining(goal_m_)) first_path_cells_ = {*cell};
  } else {
    const bool first = first_path_cells_.empty();
    const auto search = [&](const map::OccupancyGrid& map, const std::vector<Cell>& blocked) {
      return PlanGlobalPath(
          map, [&](double r) { return inflation_.Inflated(blocked, r); }, pose.p_m, goal_m_,
          config_.global_planner, ReplanRadii(), config_.smoothing, config_.tracking.spacing_m,
          config_.plan_budget, &last_plan_status_, footprint_inflation_m());
    };
    // The cells given up (AvoidAhead) are blocked for each search, not on the planning map.
    const auto replan = [&]() {
      if (avoided_cells_.empty()) return search(planning_map_, sensed_blocked_);
      map::OccupancyGrid map = planning_map_;
      std::vector<Cell> blocked = sensed_blocked_;
      for (const Cell& c : avoided_cells_) {
        map.SetBlocked(c, true);
        blocked.push_back(c);
      }
      return search(map, blocked);
    };
    std::optional<GlobalPath> path = first ? FirstPlan(pose.p_m) : replan();
    if (!path && !first && !avoided_cells_.empty()) {
      avoided_cells_.clear();  // they leave no way to the goal: the planner has them back
      path = replan();
    }
    if (!path) return false;
    MarkTightCells(*path);
    path_inflation_m_ = path->inflation_m;
    tracker_.SetPath(std::move(path->points_m), std::move(path->key_points));
    if (first_path_cells_.empty()) first_path_cells_ = std::move(path->cells);
  }
  progress_.Rebaseline();  // a new path is not progress
  return true;
}

bool FusionPlanner::Start(const Pose2& pose, double t_s) {
  progress_.Restart(t_s);
  tracker_.set_guide_point_m(goal_m_);
  guide_m_ = goal_m_;
  if (!Plan(pose)) {
    Log(t_s, "no_path", last_plan_status_ == planning::PlanStatus::kBudgetExhausted
                            ? "the planning budget ran out before a path from the start was found"
                            : "no path from the start to the goal on the known map");
    return false;
  }
  Log(t_s, "plan",
      config_.global_planner + ": " + std::to_string(path_m().size()) + " points, " +
          std::to_string(key_points().size()) + " key points");
  return true;
}

std::vector<FusionPlanner::BeamSpan> FusionPlanner::SensedReach(const ScanView& scan) const {
  const std::vector<double>& angles = *scan.angles_rad;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<BeamSpan> spans(angles.size(), BeamSpan{kInf, 0.0});
  const auto everything = [&] {
    std::fill(spans.begin(), spans.end(), BeamSpan{0.0, kInf});
    return spans;
  };
  if (!std::is_sorted(angles.begin(), angles.end()) || angles.empty()) return everything();
  const double half_side = 0.5 * known_.resolution_m();
  const double r = half_side * std::sqrt(2.0);
  // A margin on the line-square test against rounding in the walk (a millionth of a cell).
  const double slack = 1e-6 * known_.resolution_m();
  const std::vector<Vec2>& directions = window_.beam_directions();
  const std::vector<Cell>& hit_cells = window_.unknown_cells();  // sorted
  const double first = angles.front();
  const double spacing =
      angles.size() > 1 ? (angles.back() - first) / static_cast<double>(angles.size() - 1) : 0.0;
  for (const Cell& c : sensed_blocked_) {
    // A cell a beam of this scan ends in is not cleared by any beam of it.
    if (std::binary_search(hit_cells.begin(), hit_cells.end(), c)) continue;
    const Vec2 v = known_.CellCenter(c) - scan.pose.p_m;
    const double d = v.norm();
    if (d <= r * (1.0 + 1e-9)) return everything();
    // The cell's bearing in the sensor frame, in [first, first + 2 pi), and its half-width
    // (at least asin(r / d), its tangent; widened by the bearing's error and against rounding
    // in the beams' directions): the square test below keeps the spans what exact angles give.
    const double bearing =
        first + kPi + WrapToPi(ApproxAtan2(v.y(), v.x()) - scan.pose.yaw_rad - first - kPi);
    const double half = r / std::sqrt(d * d - r * r) + kApproxAtan2ErrorRad + 1e-6;
    const auto mark = [&](double lo, double hi) {
      for (std::size_t b = FirstAtLeast(angles, lo, spacing); b < angles.size() && angles[b] <= hi;
           ++b) {
        // The beam's line meets the cell's square only when the centre is within the square's
        // half-width across the beam (a beam through the disc may pass beside the square).
        const Vec2& u = directions[b];
        if (std::abs(u.x() * v.y() - u.y() * v.x()) >
            half_side * (std::abs(u.x()) + std::abs(u.y())) + slack)
          continue;
        BeamSpan& beam = spans[b];
        beam.from_m = std::min(beam.from_m, d - r);
        beam.to_m = std::max(beam.to_m, d + r);
      }
    };
    mark(bearing - half, bearing + half);
    // The interval's wrapped ends, where they reach the beams.
    if (bearing + half - 2.0 * kPi >= first)
      mark(bearing - half - 2.0 * kPi, bearing + half - 2.0 * kPi);
    if (bearing - half + 2.0 * kPi <= angles.back())
      mark(bearing - half + 2.0 * kPi, bearing + half + 2.0 * kPi);
  }
  return spans;
}

void FusionPlanner::ClearBeams(const ScanView& scan) {
  // Only sensed cells are blocked on the planning map and free on the known one: with none,
  // or none near a beam, that beam clears nothing.
  if (sensed_blocked_.empty()) return;
  const std::vector<BeamSpan> spans = SensedReach(scan);
  const std::vector<Cell>& hit_cells = window_.unknown_cells();  // sorted
  // A beam starts its walk a cell short of the nearest sensed cell it can meet: at once when no
  // known obstacle (which would end it) is that near the scan's origin, else once one is
  // found not to lie before that.
  const double res = known_.resolution_m();
  const double known_clear_m = window_.KnownClearance(scan.pose.p_m) - res;
  for (std::size_t b = 0; b < scan.ranges_m->size(); ++b) {
    if (spans[b].to_m <= 0.0) continue;
    const double range = std::min((*scan.ranges_m)[b], scan.max_range_m);
    const double from = std::max(0.0, spans[b].from_m - res);
    if (from >= range) continue;  // every cell it can meet lies beyond its return
    const Vec2& direction = window_.beam_directions()[b];
    const Vec2 end = scan.pose.p_m + range * direction;
    const auto end_cell = known_.CellContaining(end);
    const bool hit = (*scan.ranges_m)[b] < scan.max_range_m;
    // Beyond the known map's clear disc: a known obstacle (or the map's edge) before `from`
    // ends the beam before it can meet a sensed cell (map::FirstBlocked crosses the lines the
    // cell walk crosses, to the bit). In BARN's mapless worlds this spares 99 % of the cells
    // the beams walked (11300 a scan in world 0, where almost no scan clears anything).
    if (from >= known_clear_m) {
      if (!known_blocks_) known_blocks_ = map::SharedBlockGrid(known_);
      if (std::isfinite(map::FirstBlocked(known_, *known_blocks_, scan.pose.p_m, direction, from)))
        continue;
    }
    map::TraverseRay(
        known_, scan.pose.p_m, direction, std::min(range, spans[b].to_m),
        [&](Cell c, double) {
          if (hit && end_cell && c == *end_cell) return false;  // the cell of the return stays
          if (!known_.InBounds(c) || known_.IsBlocked(c))
            return false;  // a known wall ends the beam
          // A cell another beam of this scan ends in stays: a body that covers part of a cell
          // (a mover) is hit by some beams and passed by others, and cleared here and marked
          // again after, the cell would be a fresh one on every scan, a replan each time.
          if (planning_map_.IsBlocked(c) &&
              !std::binary_search(hit_cells.begin(), hit_cells.end(), c)) {
            // A cell blocked on the planning map and free on the known one is a sensed one.
            const auto sensed = std::find(sensed_blocked_.begin(), sensed_blocked_.end(), c);
            NAVBED_CHECK(sensed != sensed_blocked_.end(), c.i, c.j);
            planning_map_.SetBlocked(c, false);
            sensed_blocked_.erase(sensed);
          }
          return true;
        },
        from);
  }
}

void FusionPlanner::OnTracks(const std::vector<TrackedObstacle>& tracks, double t_s) {
  tracks_ = tracks;
  tracks_t_s_ = t_s;
}

std::vector<TrackedObstacle> FusionPlanner::TracksNow(double t_s) const {
  std::vector<TrackedObstacle> now = tracks_;
  for (TrackedObstacle& track : now) track.p_m += (t_s - tracks_t_s_) * track.v_mps;
  return now;
}

std::vector<TrackedObstacle> FusionPlanner::TracksAt(double t_s) const {
  std::vector<TrackedObstacle> moving = TracksNow(t_s);
  moving.erase(std::remove_if(moving.begin(), moving.end(),
                              [this](const TrackedObstacle& track) {
                                return track.v_mps.norm() < config_.moving_track_min_speed_mps;
                              }),
               moving.end());
  return moving;
}

void FusionPlanner::OnScan(const ScanView& scan, double t_s) {
  if (config_.scan_tracking) {
    scan_tracker_.Update(scan, known_, t_s);
    OnTracks(scan_tracker_.tracks(), t_s);
  }
  window_.Update(scan);
  if (config_.global_planner == "none") return;
  ClearBeams(scan);
  std::vector<Cell> fresh;
  for (const Cell& c : window_.unknown_cells()) {
    if (planning_map_.IsBlocked(c)) continue;
    planning_map_.SetBlocked(c, true);
    sensed_blocked_.push_back(c);
    fresh.push_back(c);
  }
  if (config_.window_memory) window_.Remember(sensed_blocked_);
  // Replan when a newly sensed cell lies on the path ahead.
  const double near = config_.local.rollout.radius_m + 0.5 * known_.resolution_m();
  const std::vector<Vec2>& path = path_m();
  for (const Cell& c : fresh) {
    const Vec2 centre = known_.CellCenter(c);
    bool on_path = false;
    for (std::size_t k = tracker_.closest(); k < path.size() && !on_path; ++k) {
      on_path = known_.CellContaining(path[k]) == c || (path[k] - centre).norm() < near;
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

void FusionPlanner::StartRecovery(const Pose2& pose, double t_s, const std::string& reason) {
  ++recoveries_;
  ++recoveries_in_a_row_;
  oscillation_.Clear();
  rest_.Clear();
  progress_.Restart(t_s);  // give the recovery time to work
  if (recoveries_in_a_row_ > config_.max_recoveries) {
    stuck_ = true;
    Log(t_s, "stuck", std::to_string(config_.max_recoveries) + " recoveries in a row without progress");
    return;
  }
  // Two behaviours in turn: replan and turn to face the (new) path; back off.
  if ((recoveries_in_a_row_ - 1) % 2 == 0) {
    // A replanning recovery where the last one found the robot, with the motions between
    // them tried, and the robot wedged (inside its footprint margin: what it holds is less
    // than the local planner's footprint): the way ahead is one it cannot take (a gap its
    // footprint fits only at an angle it does not reach, say); the planner gives it up.
    const bool same_place = recoveries_in_a_row_ > 2 &&
                            (pose.p_m - last_replan_stall_m_).norm() < kSamePlaceM &&
                            RadiusHeld(pose) < config_.local.rollout.radius_m;
    last_replan_stall_m_ = pose.p_m;
    if (same_place) {
      const std::size_t before = avoided_cells_.size();
      AvoidAhead(pose);
      Log(t_s, "avoid",
          "failed twice here: " + std::to_string(avoided_cells_.size() - before) +
              " cells of the path ahead given up");
    }
    // Forget what was sensed before this scan (a body that moved away, say), then replan.
    // With the window's memory the cells stay: the beams already clear what the lidar now
    // sees through, and what it cannot see (behind it) is what a recovery backs into.
    if (!config_.window_memory) {
      planning_map_ = known_;
      for (const Cell& c : window_.unknown_cells()) planning_map_.SetBlocked(c, true);
      sensed_blocked_ = window_.unknown_cells();
    }
    const bool planned = config_.global_planner != "none" && Plan(pose);
    if (planned) ++replans_;
    Log(t_s, "recovery",
        reason +
            (config_.window_memory ? ": kept the sensed cells and "
                                   : ": cleared the sensed cells and ") +
            (planned ? "replanned" : "kept the path") + ", rotating towards the guide");
    recovery_.Begin(RecoveryMotion::Kind::kRotate, pose, t_s, window_);
  } else {
    recovery_.Begin(RecoveryMotion::Kind::kBackOff, pose, t_s, window_);
    Log(t_s, "recovery", reason + ": moving away from the nearest obstacle");
  }
}

void FusionPlanner::AvoidAhead(const Pose2& pose) {
  const std::vector<double> radii = inflation_radii_m();
  const double from = *std::max_element(radii.begin(), radii.end()) + known_.resolution_m();
  bool entered = false;
  for (const Vec2& p : tracker_.PathAhead()) {
    const double d = (p - pose.p_m).norm();
    if (d > from + kAvoidLengthM && entered) break;
    if (d < from || d > from + kAvoidLengthM) continue;
    entered = true;
    const auto cell = known_.CellContaining(p);
    if (!cell || known_.IsBlocked(*cell)) continue;
    if (std::find(avoided_cells_.begin(), avoided_cells_.end(), *cell) == avoided_cells_.end())
      avoided_cells_.push_back(*cell);
  }
}

Twist2 FusionPlanner::Control(const Pose2& pose, const Twist2& twist, double t_s,
                              const std::vector<TrackedObstacle>& obstacles) {
  spare_arcs_ = std::move(last_local_.arcs);  // for the local planner to reuse
  last_local_ = LocalPlan{};
  last_obstacles_.clear();
  if (stuck_ || path_m().empty()) return Twist2{0.0, 0.0};
  tracker_.Update(pose, [&](std::size_t key) {
    Log(t_s, "key_point", "reached key point " + std::to_string(key));
  });
  const bool tight = InTightPassage(pose);
  guide_m_ = GuideFrom(pose, tight);
  if (progress_.Update(tracker_.RemainingFrom(pose.p_m), t_s)) {
    recoveries_in_a_row_ = 0;
    rested_since_progress_ = false;
  }
  const int manoeuvres = recovery_.manoeuvres();
  // A recovery turns the robot to the way the path goes from here (a key point ahead may lie
  // off that way: the local planner would then be turned against the path it follows).
  const std::optional<Twist2> command =
      recovery_.active()
          ? recovery_.Drive(pose, t_s, GuideFrom(pose, tight, config_.tracking.key_point_radius_m),
                            window_)
          : std::nullopt;
  if (recovery_.manoeuvres() > manoeuvres) {
    Log(t_s, "manoeuvre",
        "backing off got nowhere: " + std::to_string(recovery_.manoeuvre_steps().size()) +
            " straight drives and turns planned");
  }
  if (command) return *command;
  if (yielding()) {
    progress_.Restart(t_s);  // waiting for a mover is not a lack of progress
    oscillation_.Clear();
    rest_.Clear();
  }
  if (progress_.Stalled(t_s)) {
    StartRecovery(
        pose, t_s,
        "no progress for " + std::to_string(static_cast<int>(progress_.timeout_s())) + " s");
    if (stuck_ || recovery_.active()) return Twist2{0.0, 0.0};
  } else if (oscillation_.Oscillating(t_s, pose.p_m)) {
    StartRecovery(pose, t_s, "oscillation");
    if (stuck_ || recovery_.active()) return Twist2{0.0, 0.0};
  } else if (local_->memoryless() && config_.rest_timeout_s > 0.0 && !rested_since_progress_ &&
             rest_.Resting(t_s)) {
    rested_since_progress_ = true;
    StartRecovery(pose, t_s,
                  "at rest by choice for " + FormatNumber(config_.rest_timeout_s) + " s");
    if (stuck_ || recovery_.active()) return Twist2{0.0, 0.0};
  }
  LocalPlanInput input;
  input.pose = pose;
  input.twist = twist;
  input.t_s = t_s;
  input.window = &window_;
  input.guide_point_m = guide_point_m();
  input.path_m = tracker_.PathAhead();
  input.path_spacing_m = config_.tracking.spacing_m;
  input.goal_m = goal_m_;
  input.obstacles = obstacles.empty() ? TracksAt(t_s) : obstacles;
  if (tight) {
    input.footprint_radius_m = config_.local.robot_radius_m + config_.tight_margin_m;
    input.max_speed_mps = config_.tight_speed_mps;
  }
  PlanLocally(input, twist);
  if (yielding()) {
    Yield(input, twist, t_s);
  } else {
    MaybeYield(pose, input.obstacles, t_s);
    if (yielding()) Yield(input, twist, t_s);
  }
  last_obstacles_ = std::move(input.obstacles);
  if (!last_local_.stoppable) ++non_stoppable_cycles_;
  for (const auto& [reason, count] : last_local_.rejected) rejections_[reason] += count;
  oscillation_.Record(t_s, pose.p_m, last_local_.command.w_radps);
  // Resting by choice: with nothing tracked (a mover standing still may be waited for) and a
  // command that drives to be had.
  rest_.Record(t_s, input.obstacles.empty() && tracks_.empty() && !yielding() &&
                        !last_local_.braking && last_local_.can_translate &&
                        AtRest(twist, last_local_.command));
  return last_local_.command;
}

bool FusionPlanner::Threatened(const Pose2& pose,
                               const std::vector<TrackedObstacle>& movers) const {
  if (!config_.yield || config_.local.rollout.polygon || movers.empty()) return false;
  const Rollout* chosen = last_local_.chosen_arc();
  const bool into_contact =
      last_local_.braking || !chosen || chosen->time_to_moving_contact_s < config_.yield_threat_s;
  if (!into_contact) return false;
  // Only where the mover cannot be passed: the known map's clearance at the robot (half a
  // passage's width where the robot keeps to its middle) under the robot's disc and the
  // mover's side by side with a comfort gap between them. In the open the local planner steps
  // aside; yielding there only takes the robot off its way (measured: with no such rule,
  // circle crossings arrive 477 of 500 against 493, with the lidar tracker 198 against 463).
  const double radius = config_.local.rollout.radius_m;
  const double half_width = window_.KnownClearance(pose.p_m);
  for (const TrackedObstacle& mover : movers) {
    const double side_by_side =
        radius + mover.radius_m + config_.local.prediction.margin_m + 0.5 * config_.refuge.gap_m;
    if (half_width >= side_by_side) continue;
    const Prediction prediction({mover}, config_.local.prediction);
    for (double t = 0.0; t <= config_.yield_threat_s; t += 0.1) {
      if (prediction.Within(pose.p_m, t, radius, 0.0)) return true;
    }
  }
  return false;
}

void FusionPlanner::MaybeYield(const Pose2& pose, const std::vector<TrackedObstacle>& movers,
                               double t_s) {
  if (!Threatened(pose, movers)) return;
  const double radius = footprint_inflation_m();  // the passage: the footprint's own
  const map::OccupancyGrid grid = inflation_.Inflated(sensed_blocked_, radius);
  const std::optional<RefugeWay> way =
      FindRefuge(grid, pose.p_m, config_.local.rollout.radius_m,
                 Prediction(movers, config_.local.prediction), config_.refuge);
  if (!way || way->points_m.empty()) return;
  yield_way_ = way->points_m;
  yield_since_s_ = t_s;
  ++yields_;
  std::ostringstream detail;
  detail.precision(2);
  detail << std::fixed << "a mover would reach the robot within " << config_.yield_threat_s
         << " s: a refuge " << way->length_m << " m away";
  Log(t_s, "yield", detail.str());
}

void FusionPlanner::Yield(LocalPlanInput& input, const Twist2& twist, double t_s) {
  // Free: the local planner drives on towards its guide (not merely turning where it stands,
  // which a refuge always allows, nor fleeing the mover) with no predicted contact at all.
  const Rollout* chosen = last_local_.chosen_arc();
  const bool free = !last_local_.braking && chosen && chosen->command.v_mps != 0.0 &&
                    std::isinf(chosen->time_to_moving_contact_s) && !chosen->poses.empty() &&
                    (chosen->poses.back().p_m - input.guide_point_m).norm() <
                        (input.pose.p_m - input.guide_point_m).norm();
  const double held = t_s - yield_since_s_;
  if ((free && held >= config_.yield_min_s) || held > config_.yield_max_s) {
    yield_way_.clear();
    Log(t_s, "yield_end", free ? "a way on free of the movers" : "waited too long");
    progress_.Restart(t_s);
    return;  // the local planner's plan stands
  }
  // On to the refuge: the way's points from the nearest one on; at the refuge, hold still.
  const Vec2 refuge = yield_way_.back();
  if ((input.pose.p_m - refuge).norm() <= kRefugeReachedM) {
    last_local_ = LocalPlan{};
    last_local_.command = BrakingCommand(twist, config_.local.limits, config_.local.period_s);
    last_local_.braking = true;
    last_local_.brake_reason = "yielding at a refuge";
    return;
  }
  std::size_t nearest = 0;
  for (std::size_t k = 1; k < yield_way_.size(); ++k) {
    if ((yield_way_[k] - input.pose.p_m).norm() < (yield_way_[nearest] - input.pose.p_m).norm())
      nearest = k;
  }
  LocalPlanInput way = input;
  way.path_m.assign(yield_way_.begin() + static_cast<std::ptrdiff_t>(nearest), yield_way_.end());
  way.guide_point_m = refuge;
  way.prediction_horizon_s = config_.local.rollout.horizon_s;
  PlanLocally(way, twist);
}

double FusionPlanner::RadiusHeld(const Pose2& pose) const {
  const double margin_radius = config_.local.rollout.radius_m;
  const auto clearance = [this](const Vec2& p) { return window_.Clearance(p); };
  // The disc's surface, or the polygon's outline (its own bound).
  if (config_.local.rollout.polygon) {
    return config_.local.robot_radius_m +
           config_.local.rollout.polygon->SurfaceLowerBound(pose.p_m, std::cos(pose.yaw_rad),
                                                            std::sin(pose.yaw_rad), 0.0, clearance,
                                                            margin_radius);
  }
  const double blur = 0.5 * std::sqrt(2.0) * window_.resolution_m();
  return window_.Clearance(pose.p_m) - blur;
}

void FusionPlanner::PlanLocally(LocalPlanInput& input, const Twist2& twist) {
  // The last cycle's arcs go back to the local planner, which may reuse their memory.
  input.spare_arcs = &spare_arcs_;
  last_local_ = local_->Compute(input);
  input.spare_arcs = nullptr;
  // Escape: a robot at rest inside the footprint margin (pushed, sensed late, or where the
  // clearance's lower bound reads up to half a window-cell diagonal short) finds every move
  // "in collision" (at most turning on the spot is left) and would stay frozen. Then, and only
  // then, the footprint shrinks for this cycle to what the robot has now (never below the
  // robot itself), so that any move that gets no closer is allowed.
  if (last_local_.can_translate || std::abs(twist.v_mps) >= 0.05) return;
  const double margin_radius =
      input.footprint_radius_m > 0.0 ? input.footprint_radius_m : config_.local.rollout.radius_m;
  const double footprint = std::clamp(RadiusHeld(input.pose) - kEscapeSlackM,
                                      config_.local.robot_radius_m, margin_radius);
  if (footprint >= margin_radius) return;
  input.footprint_radius_m = footprint;
  LocalPlan escape = local_->Compute(input);
  if (!escape.can_translate) return;
  last_local_ = std::move(escape);
  ++escapes_;
}

}  // namespace navbed::control
