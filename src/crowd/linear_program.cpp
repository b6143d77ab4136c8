#include "crowd/linear_program.hpp"

#include <cmath>
#include <optional>

namespace navbed::crowd {
namespace {

constexpr double kEpsilon = 1e-9;

/// The optimum on the boundary line of planes[k], within the speed disc and planes[0, k):
/// nearest `target`, or (direction_mode) farthest along unit `target`. None if that part of
/// the line is empty.
std::optional<Vec2> OnLine(const std::vector<HalfPlane>& planes, std::size_t k, double radius,
                           const Vec2& target, bool direction_mode) {
  const HalfPlane& line = planes[k];
  const double along = line.point.dot(line.direction);
  const double discriminant = along * along + radius * radius - line.point.squaredNorm();
  if (discriminant < 0.0) return std::nullopt;  // the speed disc misses the line
  const double root = std::sqrt(discriminant);
  double t_left = -along - root, t_right = -along + root;
  for (std::size_t i = 0; i < k; ++i) {
    const double denominator = Det(line.direction, planes[i].direction);
    const double numerator = Det(planes[i].direction, line.point - planes[i].point);
    if (std::abs(denominator) <= kEpsilon) {  // parallel lines
      if (numerator < 0.0) return std::nullopt;
      continue;
    }
    const double t = numerator / denominator;
    if (denominator >= 0.0) {
      t_right = std::min(t_right, t);
    } else {
      t_left = std::max(t_left, t);
    }
    if (t_left > t_right) return std::nullopt;
  }
  double t;
  if (direction_mode) {
    t = target.dot(line.direction) > 0.0 ? t_right : t_left;
  } else {
    t = std::clamp(line.direction.dot(target - line.point), t_left, t_right);
  }
  return line.point + t * line.direction;
}

/// The 2-D program over `planes`; returns the index of the first plane it could not satisfy
/// (planes.size() when all are), with `result` the optimum over the planes before it.
std::size_t Solve2d(const std::vector<HalfPlane>& planes, double radius, const Vec2& target,
                    bool direction_mode, Vec2& result) {
  if (direction_mode) {
    result = target * radius;
  } else if (target.squaredNorm() > radius * radius) {
    result = target.normalized() * radius;
  } else {
    result = target;
  }
  for (std::size_t i = 0; i < planes.size(); ++i) {
    if (Violation(planes[i], result) <= 0.0) continue;
    const std::optional<Vec2> on_line = OnLine(planes, i, radius, target, direction_mode);
    if (!on_line) return i;
    result = *on_line;
  }
  return planes.size();
}

/// The 3-D fallback from plane `first` on: keep planes[0, hard), minimise the largest
/// violation of the others (the paper's "project on the boundaries of the violated planes").
void Solve3d(const std::vector<HalfPlane>& planes, std::size_t hard, std::size_t first,
             double radius, Vec2& result) {
  double distance = 0.0;
  for (std::size_t i = first; i < planes.size(); ++i) {
    if (Violation(planes[i], result) <= distance) continue;
    std::vector<HalfPlane> projected(planes.begin(), planes.begin() + static_cast<long>(hard));
    for (std::size_t j = hard; j < i; ++j) {
      HalfPlane line;
      const double determinant = Det(planes[i].direction, planes[j].direction);
      if (std::abs(determinant) <= kEpsilon) {
        if (planes[i].direction.dot(planes[j].direction) > 0.0) continue;  // same direction
        line.point = 0.5 * (planes[i].point + planes[j].point);
      } else {
        line.point = planes[i].point +
                     (Det(planes[j].direction, planes[i].point - planes[j].point) / determinant) *
                         planes[i].direction;
      }
      line.direction = (planes[j].direction - planes[i].direction).normalized();
      projected.push_back(line);
    }
    const Vec2 before = result;
    const Vec2 into(-planes[i].direction.y(), planes[i].direction.x());  // its allowed side
    if (Solve2d(projected, radius, into, true, result) < projected.size()) result = before;
    distance = Violation(planes[i], result);
  }
}

}  // namespace

Vec2 SolveVelocity(const std::vector<HalfPlane>& planes, std::size_t hard, double max_speed,
                   const Vec2& preferred) {
  Vec2 result = Vec2::Zero();
  const std::size_t failed = Solve2d(planes, max_speed, preferred, false, result);
  if (failed < planes.size()) Solve3d(planes, hard, failed, max_speed, result);
  return result;
}

}  // namespace navbed::crowd
