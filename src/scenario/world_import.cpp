#include "scenario/world_import.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

namespace navbed::scenario {

std::string ExactNumber(double value) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, error == std::errc() ? end : buffer);
}

namespace {

std::string Pair(const Vec2& p) {
  return "[" + ExactNumber(p.x()) + ", " + ExactNumber(p.y()) + "]";
}

/// The cylinders grouped by radius, each group's centres in file order.
std::map<double, std::vector<Vec2>> ByRadius(const map::SdfWorld& world) {
  std::map<double, std::vector<Vec2>> groups;
  for (const map::Disc& d : world.cylinders) groups[d.radius_m].push_back(d.center_m);
  return groups;
}

void WriteShapes(const map::SdfWorld& world, std::ostringstream& out) {
  out << "  shapes:\n";
  out << "    cylinders:" << (world.cylinders.empty() ? " []\n" : "\n");
  for (const auto& [radius, centres] : ByRadius(world)) {
    out << "      - radius_m: " << ExactNumber(radius) << "\n        centers_m: [";
    for (std::size_t k = 0; k < centres.size(); ++k) {
      out << (k ? (k % 6 == 0 ? ",\n          " : ", ") : "") << Pair(centres[k]);
    }
    out << "]\n";
  }
  out << "    boxes:" << (world.boxes.empty() ? " []\n" : "\n");
  for (const map::OrientedBox& b : world.boxes) {
    out << "      - {center_m: " << Pair(b.center_m) << ", size_m: " << Pair(2.0 * b.half_size_m)
        << ", yaw_rad: " << ExactNumber(b.yaw_rad) << "}\n";
  }
}

}  // namespace

std::pair<Vec2, Vec2> ExtentAround(const map::SdfWorld& world, const ImportSettings& settings) {
  const Vec2 reach(settings.goal_tolerance_m, settings.goal_tolerance_m);
  Vec2 lo = settings.start.p_m.cwiseMin(settings.goal_m - reach);
  Vec2 hi = settings.start.p_m.cwiseMax(settings.goal_m + reach);
  for (const map::Disc& d : world.cylinders) {
    const Vec2 r(d.radius_m, d.radius_m);
    lo = lo.cwiseMin(d.center_m - r), hi = hi.cwiseMax(d.center_m + r);
  }
  for (const map::OrientedBox& b : world.boxes) {
    const double r = b.half_size_m.norm();  // the box's circumscribed disc
    lo = lo.cwiseMin(b.center_m - Vec2(r, r)), hi = hi.cwiseMax(b.center_m + Vec2(r, r));
  }
  const double res = settings.resolution_m, m = settings.margin_m;
  const Vec2 origin((std::floor((lo.x() - m) / res)) * res, (std::floor((lo.y() - m) / res)) * res);
  const Vec2 top((std::ceil((hi.x() + m) / res)) * res, (std::ceil((hi.y() + m) / res)) * res);
  return {origin, top - origin};
}

std::string ImportedScenarioYaml(const map::SdfWorld& world, const ImportSettings& settings) {
  const auto [origin, size] = ExtentAround(world, settings);
  std::ostringstream out;
  out << "# Imported by navbed import from " << settings.source << ": " << world.cylinders.size()
      << " cylinders and " << world.boxes.size() << " boxes of " << world.models.size()
      << " static models.\n";
  out << "name: " << settings.name << "\n";
  out << "map:\n  resolution_m: " << ExactNumber(settings.resolution_m) << "\n";
  out << "  extent: {origin_m: " << Pair(origin) << ", size_m: " << Pair(size) << "}\n";
  WriteShapes(world, out);
  out << "start: {x_m: " << ExactNumber(settings.start.p_m.x())
      << ", y_m: " << ExactNumber(settings.start.p_m.y())
      << ", yaw_rad: " << ExactNumber(settings.start.yaw_rad) << "}\n";
  out << "goal: {x_m: " << ExactNumber(settings.goal_m.x())
      << ", y_m: " << ExactNumber(settings.goal_m.y())
      << ", tolerance_m: " << ExactNumber(settings.goal_tolerance_m) << "}\n";
  out << settings.extra_yaml;
  return out.str();
}

namespace barn {

Vec2 PathCellToWorld(std::int64_t x, std::int64_t y) {
  return Vec2(0.15 * static_cast<double>(x) - 4.575, 0.15 * static_cast<double>(y) + 5.075);
}

double ReferenceLengthM(const map::Int64Matrix& path) {
  Vec2 previous = kStart.p_m;
  double length = 0.0;
  for (std::int64_t r = 0; r < path.rows; ++r) {
    const Vec2 p = PathCellToWorld(path.at(r, 0), path.at(r, 1));
    length += (p - previous).norm();
    previous = p;
  }
  return length + (kGoalM - previous).norm();
}

ImportSettings Settings(const std::string& name, const std::string& source, double resolution_m,
                        const std::string& prior, double reference_length_m) {
  ImportSettings s;
  s.name = name;
  s.source = source;
  s.resolution_m = resolution_m;
  s.start = kStart;
  s.goal_m = kGoalM;
  s.goal_tolerance_m = kGoalToleranceM;
  std::ostringstream extra;
  // The Jackal: the challenge's footprint (0.42 m x 0.33 m), Clearpath's wheels (0.098 m on a
  // 0.37 m track) and top speed (2 m/s).
  extra
      << "robot: {footprint_m: [[-0.21, -0.165], [0.21, -0.165], [0.21, 0.165], [-0.21, 0.165]],\n"
         "        max_speed_mps: 2.0, max_yaw_rate_radps: 2.0,\n"
         "        max_accel_mps2: 2.0, max_yaw_accel_radps2: 4.0, wheel_radius_m: 0.098,\n"
         "        wheel_base_m: 0.37}\n";
  // Skid-steered, it slips: 5 % (which also makes each seed a different run).
  extra << "motors: {slip: 0.05}\n";
  extra << "lidar: {beams: 720, fov_rad: 4.71238898038469, range_m: 30.0, rate_hz: 20}\n";
  // Cluttered and seen through 270 degrees: the DWA keeps rollouts that meet an obstacle
  // beyond their braking distance (obstacle_distance, Fox et al.'s dist), and the window
  // remembers what the lidar saw before.
  extra << "planner:\n  prior: " << prior << "\n  window: {memory: true}\n"
        << "  critics:\n    - {name: heading, weight: 0.3}\n    - {name: velocity, weight: 0.2}\n"
        << "    - {name: path, weight: 0.3}\n    - {name: obstacle_distance, weight: 0.2}\n";
  extra << "sim: {physics_hz: 240, control_hz: 10, time_limit_s: " << ExactNumber(kTimeLimitS)
        << "}\n";
  extra << "benchmark: {reference_length_m: " << ExactNumber(reference_length_m)
        << ", reference_speed_mps: " << ExactNumber(kReferenceSpeedMps) << "}\n";
  s.extra_yaml = extra.str();
  return s;
}

}  // namespace barn

}  // namespace navbed::scenario
