#include "render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/angles.hpp"

namespace navbed::render {
namespace {

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

// Green (best) to red (worst) through yellow.
Rgba ScoreColour(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const auto channel = [](double x) { return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(x, 0.0, 1.0))); };
  return Rgba{channel(2.0 * t), channel(2.0 * (1.0 - t)) , 0, 110};
}

/// Cells between grid lines (SceneOptions): 1, a metre's worth, or 0 for none.
int GridLineStep(const SceneInput& in) {
  const int cells = std::max(in.width, in.height);
  if (cells <= SceneOptions::kMaxGridLines) return 1;
  const int metre = std::max(1, static_cast<int>(std::lround(1.0 / in.resolution_m)));
  return cells / metre <= SceneOptions::kMaxGridLines ? metre : 0;
}

/// The map: grid lines, the closed border, static obstacles, the unknown ones, the window.
void AddMap(const SceneInput& in, const SceneOptions& options, Scene& scene) {
  const double res = in.resolution_m;
  // Grid lines: one per cell edge (or per metre, see SceneOptions), inside the map.
  const int step = GridLineStep(in);
  if (options.grid_lines && step > 0) {
    for (int i = 0; i <= in.width; i += step) {
      const double x = in.origin_m.x() + i * res;
      scene.lines.push_back({Kind::kGridLine, {Vec2(x, scene.world_lo_m.y()), Vec2(x, scene.world_hi_m.y())},
                             colours::kGridLine, 1.0, false});
    }
    for (int j = 0; j <= in.height; j += step) {
      const double y = in.origin_m.y() + j * res;
      scene.lines.push_back({Kind::kGridLine, {Vec2(scene.world_lo_m.x(), y), Vec2(scene.world_hi_m.x(), y)},
                             colours::kGridLine, 1.0, false});
    }
  }
  // The map's closed border.
  {
    const Vec2 lo = scene.world_lo_m, hi = scene.world_hi_m;
    scene.lines.push_back({Kind::kBorder, {lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y()), lo}, colours::kBorder, 2.0, false});
  }
  // Static obstacles: the merged rectangles.
  if (in.static_rects) {
    for (const map::CellRect& r : *in.static_rects) {
      const Vec2 lo = in.origin_m + res * Vec2(r.i0, r.j0), hi = in.origin_m + res * Vec2(r.i1, r.j1);
      scene.boxes.push_back({Kind::kStatic, 0.5 * (lo + hi), 0.5 * (hi - lo), 0.0, 0.5, colours::kStatic, false});
    }
  }
  // Unknown obstacles: grey once sensed, outlined before.
  for (std::size_t k = 0; k < in.unknown_cells.size(); ++k) {
    const Cell c = in.unknown_cells[k];
    const bool sensed = k < in.unknown_sensed.size() && in.unknown_sensed[k];
    const Vec2 centre = in.origin_m + res * Vec2(c.i + 0.5, c.j + 0.5);
    scene.boxes.push_back({sensed ? Kind::kUnknownSensed : Kind::kUnknownHidden, centre, Vec2(0.5 * res, 0.5 * res),
                           0.0, 0.5, sensed ? colours::kUnknownSensed : colours::kUnknownHidden, !sensed});
  }
  // The rolling window.
  if ((in.window_hi_m - in.window_lo_m).minCoeff() > 0.0) {
    const Vec2 lo = in.window_lo_m, hi = in.window_hi_m;
    scene.lines.push_back({Kind::kWindow, {lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y()), lo}, colours::kWindow, 1.5, true});
  }
}

void AddBeams(const SceneInput& in, const SceneOptions& options, Scene& scene) {
  // Lidar beams and hits.
  if (options.beams) {
    for (std::size_t b = 0; b < in.beam_ranges_m.size() && b < in.beam_angles_rad.size(); ++b) {
      const double angle = in.scan_pose.yaw_rad + in.beam_angles_rad[b];
      const Vec2 end = in.scan_pose.p_m + in.beam_ranges_m[b] * Vec2(std::cos(angle), std::sin(angle));
      if (b % 4 == 0) scene.lines.push_back({Kind::kBeam, {in.scan_pose.p_m, end}, colours::kBeam, 1.0, false});
      if (in.beam_ranges_m[b] < in.max_range_m) {
        scene.discs.push_back({Kind::kHit, end, 0.04, 0.0, colours::kHit, false});
      }
    }
  }
}

/// The global path, its key points, the local planner's arcs coloured by cost (the chosen one
/// on top) and the executed path.
void AddPlan(const SceneInput& in, const SceneOptions& options, Scene& scene) {
  // The global path and its key points.
  if (in.global_path_m.size() > 1) {
    scene.lines.push_back({Kind::kGlobalPath, in.global_path_m, colours::kGlobalPath, 2.0, true});
  }
  for (const Vec2& p : in.key_points_m) {
    scene.fans.push_back({Kind::kKeyPoint, p, StarRim(p, 0.25), colours::kKeyPoint});
  }
  // DWA candidates coloured by score, the chosen one on top.
  if (options.candidates) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const CandidateView& c : in.candidates) {
      if (std::isfinite(c.total)) lo = std::min(lo, c.total), hi = std::max(hi, c.total);
    }
    for (std::size_t k = 0; k < in.candidates.size(); ++k) {
      const CandidateView& c = in.candidates[k];
      if (!std::isfinite(c.total) || c.points_m.size() < 2 || static_cast<int>(k) == in.chosen) continue;
      const double t = hi > lo ? (c.total - lo) / (hi - lo) : 0.0;
      scene.lines.push_back({Kind::kCandidate, c.points_m, ScoreColour(t), 1.0, false});
    }
  }
  if (in.chosen >= 0 && in.chosen < static_cast<int>(in.candidates.size()) &&
      in.candidates[static_cast<std::size_t>(in.chosen)].points_m.size() > 1) {
    scene.lines.push_back({Kind::kChosen, in.candidates[static_cast<std::size_t>(in.chosen)].points_m,
                           colours::kChosen, 3.0, false});
  }
  if (in.executed_m.size() > 1) scene.lines.push_back({Kind::kExecuted, in.executed_m, colours::kExecuted, 2.5, false});
}

/// An arrow from `from` along `velocity` (a second's travel, and the body's radius beyond it).
void AddArrow(Kind kind, const Vec2& from, const Vec2& velocity, double radius_m, Rgba colour,
              Scene& scene) {
  const double speed = velocity.norm();
  if (speed <= 1e-6) return;
  const Vec2 tip = from + velocity * (1.0 + radius_m / speed);
  const Vec2 dir = velocity / speed, side(-dir.y(), dir.x());
  scene.lines.push_back({kind, {from, tip}, colour, 2.0, false});
  scene.fans.push_back({kind,
                        tip,
                        {tip + 0.15 * dir, tip - 0.1 * dir + 0.1 * side,
                         tip - 0.1 * dir - 0.1 * side, tip + 0.15 * dir},
                        colour});
}

void AddBodies(const SceneInput& in, Scene& scene) {
  // Moving bodies (pedestrians teal) with their velocity arrows.
  for (const BodyView& b : in.bodies) {
    const Kind kind = b.agent ? Kind::kAgent : Kind::kMoving;
    const Rgba colour = b.agent ? colours::kAgent : colours::kMoving;
    if (b.box) {
      scene.boxes.push_back(
          {kind, b.position_m, Vec2(b.radius_m, b.radius_m), 0.0, 0.5, colour, false});
    } else {
      scene.discs.push_back({kind, b.position_m, b.radius_m, 0.5, colour, false});
    }
    AddArrow(Kind::kVelocity, b.position_m, b.velocity_mps, b.radius_m, colour, scene);
  }
}

/// The planner's tracks: each an outlined disc where the planner has it (its velocity is the
/// string of its predicted discs), and its predicted discs outlined, fainter the further ahead.
void AddTracks(const SceneInput& in, Scene& scene) {
  for (const TrackView& track : in.tracks) {
    for (const TrackView::Ahead& ahead : track.predicted) {
      const double horizon = track.predicted.back().t_s;
      Rgba colour = colours::kPredicted;
      colour.a = static_cast<std::uint8_t>(std::lround(40.0 + 140.0 * (1.0 - ahead.t_s / horizon)));
      scene.discs.push_back({Kind::kPredicted, ahead.centre_m, ahead.radius_m, 0.0, colour, true});
    }
    scene.discs.push_back(
        {Kind::kTrack, track.position_m, track.radius_m, 0.0, colours::kTrack, true});
  }
}

/// Start, goal, and the robot on top: a disc and its heading.
void AddEndsAndRobot(const SceneInput& in, Scene& scene) {
  // Start and goal.
  {
    const Vec2 s = in.start_m;
    const double r = 0.35;
    std::vector<Vec2> rim;
    for (int k = 0; k <= 3; ++k) {
      const double angle = kPi / 2 + k * 2 * kPi / 3;
      rim.push_back(s + r * Vec2(std::cos(angle), std::sin(angle)));
    }
    scene.fans.push_back({Kind::kStart, s, rim, colours::kStart});
    scene.discs.push_back({Kind::kGoal, in.goal_m, 0.35, 0.0, colours::kGoal, true});
  }
  // The robot on top: its disc (or polygon) and its heading.
  if (in.robot_footprint_m.empty()) {
    scene.discs.push_back(
        {Kind::kRobot, in.robot.p_m, in.robot_radius_m, 0.3, colours::kRobot, false});
  } else {
    const double c = std::cos(in.robot.yaw_rad), s = std::sin(in.robot.yaw_rad);
    std::vector<Vec2> rim;
    for (const Vec2& v : in.robot_footprint_m)
      rim.push_back(in.robot.p_m + Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y()));
    rim.push_back(rim.front());
    scene.fans.push_back({Kind::kRobot, in.robot.p_m, rim, colours::kRobot});
  }
  const Vec2 heading(std::cos(in.robot.yaw_rad), std::sin(in.robot.yaw_rad));
  scene.lines.push_back({Kind::kRobotHeading, {in.robot.p_m, in.robot.p_m + in.robot_radius_m * heading},
                         colours::kRobotHeading, 2.0, false});
}

}  // namespace

std::size_t Scene::Count(Kind kind) const {
  std::size_t n = 0;
  for (const Box& b : boxes) n += b.kind == kind;
  for (const Disc& d : discs) n += d.kind == kind;
  for (const Line& l : lines) n += l.kind == kind;
  for (const Fan& f : fans) n += f.kind == kind;
  return n;
}

std::vector<Vec2> StarRim(const Vec2& centre_m, double r) {
  std::vector<Vec2> rim;
  for (int k = 0; k <= 10; ++k) {
    const double angle = kPi / 2 + k * kPi / 5;
    const double radius = k % 2 == 0 ? r : 0.4 * r;
    rim.push_back(centre_m + radius * Vec2(std::cos(angle), std::sin(angle)));
  }
  return rim;
}

Scene BuildScene(const SceneInput& in, const SceneOptions& options) {
  Scene scene;
  scene.world_lo_m = in.origin_m;
  scene.world_hi_m = in.origin_m + in.resolution_m * Vec2(in.width, in.height);
  scene.robot = in.robot;
  AddMap(in, options, scene);
  AddBeams(in, options, scene);
  AddPlan(in, options, scene);
  AddBodies(in, scene);
  AddTracks(in, scene);
  AddEndsAndRobot(in, scene);
  // The text overlay.
  scene.overlay.push_back("t " + Format("%.1f", in.time_s) + " s   v " + Format("%.2f", in.speed_mps) + " m/s");
  if (!in.outcome.empty()) scene.overlay.push_back(in.outcome);
  return scene;
}

}  // namespace navbed::render
